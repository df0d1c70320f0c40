/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | demVofFoam: DEM-VOF solid-liquid-gas flows
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912 and LIGGGHTS 3.8
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of demVofFoam, distributed under the terms of the
    GNU General Public License version 3 or later, as OpenFOAM is.

Class
    Foam::demVof::particleCouplings::DEM

Description
    Grains from LIGGGHTS (DEM), in the same process and MPI communicator as
    the fluid, exchanging drag and the pressure-gradient force with it.

    Start: LIGGGHTS runs the case's DEM input (DEM/in.liggghts); it must
    use SI units, define fix couple/cfd and couple/cfd/force, and end with
    a run (run 0 will do) so that the fixes are set up.

    Each coupling (every couplingInterval CFD steps):
      -# LIGGGHTS advances the DEM steps that span the CFD time since the
         last coupling (the CFD time step is kept a multiple of the DEM's);
      -# each rank reads the particles it owns in LIGGGHTS and sends each
         to the ranks whose part of the mesh its weights can reach (a
         sparse exchange, no all-to-all gather);
      -# the void fraction model maps them to the particle solid fraction;
         the weights of each particle's cells are kept;
      -# from the fluid at the start of the step, averaged with those
         weights (a parcel's: its sample's, below), the drag law gives K
         per particle; the fluid gets Ksl (U_p - U) spread with the same
         weights (implicit Ksl);
      -# after the fluid solve, the force on each particle is
         V_p K (U_f - U_p) (U_f the weighted average of the new fluid
         velocity) plus -V_p grad(p) and the other forces, handed to
         LIGGGHTS for the next DEM steps.  The fluid received exactly the
         opposite of the drag; both totals are logged.

    Parcels (coarse graining): with a factor f of its particle type, a DEM
    particle of diameter d is a parcel of f^3 real grains of diameter d/f
    and the same density.  Its volume is theirs (the void fraction maps it
    as it is); the drag coefficient per unit volume is the drag law's for
    the real grain diameter, so the parcel receives the drag of its f^3
    grains and its acceleration is a real grain's; the pressure-gradient
    and added-mass forces are per unit volume already.  A parcel's volume
    is spread as a particle of its diameter, so that a dense mass of
    parcels is as dense as one of grains; the fluid it sees and its drag's
    reaction have the same weights with the loose end f times wider (a
    loose parcel's own wake would else be much of the fluid it samples),
    so the exchange stays equal and opposite.  The
    contacts keep the real material's parameters on the parcel diameter
    (Bierwisch et al. 2009; docs/METHOD.md).  f = 1 (the default) is the
    real grains.

    Output: at every write time the particles as legacy VTK in
    VTK/particles/ (position, velocity, diameter, density, fluid force,
    coarse-graining factor and real grain diameter),
    with VTK/particles/particles.vtk.series for ParaView.

Usage
    In constant/couplingProperties:
    \verbatim
    particles   DEM;

    DEM
    {
        input               "DEM/in.liggghts";  // required
        couplingInterval    1;      // CFD steps per coupling, >= 1
        log                 "DEM/log.liggghts"; // default
        coarseGraining      1;      // parcels: factor f >= 1 per type,
                                    // one value or a list (f1 f2 ...)
    }

    voidFraction    { type divided; minimum 0.1; }
    drag            { type ErgunWenYu; }
    forces          { pressureGradient {} }     // default
    \endverbatim

SourceFiles
    DEM.C
    DEMStep.C
    DEMParticles.C
    DEMIO.C
    DEMRestart.C

\*---------------------------------------------------------------------------*/

#ifndef particleCouplings_DEM_H
#define particleCouplings_DEM_H

#include "particleCoupling.H"
#include "dragModel.H"
#include "voidFractionModel.H"
#include "particleForce.H"
#include "liggghtsWrapper.H"
#include "particleMap.H"
#include "PtrList.H"
#include "loadBalance.H"
#include "clockTime.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace particleCouplings
{

/*---------------------------------------------------------------------------*\
                             Class DEM Declaration
\*---------------------------------------------------------------------------*/

class DEM
:
    public particleCoupling
{
    // Private Classes

        //- The grains' momentum, mass and count (global)
        struct grainMomentum
        {
            vector P;
            scalar M;
            label n;
        };

        //- A DEM run: the grains before it, the fluid force LIGGGHTS held
        //  over it (summed), its length, gravity (the fluid's)
        struct runRecord
        {
            grainMomentum before;
            vector Ffluid;
            scalar T;
            vector g;
        };


    // Private Data

        // Settings

            //- The DEM input script
            fileName input_;

            //- CFD steps per coupling
            label couplingInterval_;

            //- LIGGGHTS log
            fileName logFile_;

            //- Coarse-graining factor of each particle type (type t at
            //  t - 1): a DEM particle of type t is a parcel of f^3 real
            //  grains of diameter d/f; one entry: every type
            scalarList coarseGraining_;


        // Models

            autoPtr<liggghtsWrapper> dem_;
            autoPtr<voidFractionModel> voidFraction_;
            autoPtr<dragModel> drag_;
            PtrList<particleForce> forces_;


        //- Where the particles are in the mesh, their cells' weights
        autoPtr<particleMap> map_;

        //- LIGGGHTS' decomposition balanced by the grains
        autoPtr<loadBalance> balance_;


        // Time

            //- DEM time minus CFD time at the start
            scalar timeOffset_;

            //- CFD time since the last coupling
            scalar timeSinceCoupling_;

            //- CFD steps since the last coupling
            label stepsSinceCoupling_;

            //- Couple at the next step (the force was handed over)
            bool coupleNext_;

            //- End the interval at the next step (endInterval)
            bool endNext_;

            //- This step ends an interval at once: it coupled and hands
            //  the force over at its end (write times)
            bool endThis_;

            //- The particles' solid fraction at the last coupling, which
            //  the fluid's reaches at a constant rate over the time the
            //  change took
            scalarField fractionTarget_;

            //- The time left until the fluid's solid fraction reaches it
            scalar rampLeft_;

            //- The last DEM run, for the momentum budget
            runRecord lastRun_;

            //- Has the first mapping been done?
            bool started_;

            //- Did LIGGGHTS start from a restart file of the start time?
            bool restarted_;


        // Particles owned by this rank in LIGGGHTS, in the order of their
        // tags

            //- LIGGGHTS' local index of each (its own order changes)
            labelList lmpIndex_;

            labelList tag_;
            pointField x_;
            vectorField Up_;
            scalarField d_;
            scalarField rhoP_;
            scalarField V_;

            //- Coarse-graining factor of each particle (of its type)
            scalarField factor_;

            //- Diameter of the real grains a particle stands for (d/f)
            scalarField dGrain_;

            //- Drag coefficient per unit particle volume
            scalarField K_;

            //- Fluid state averaged over each particle's cells
            vectorField Uf_;
            vectorField gradp_;
            scalarField epsP_;
            scalarField rhoF_;
            scalarField muF_;

            //- Force on each particle, and its drag part
            vectorField F_;
            vectorField Fdrag_;

            //- Impulse of the fluid force since the last hand-over to
            //  LIGGGHTS, and the time it spans
            vectorField impulse_;
            scalar impulseTime_;

            //- What the fluid receives back explicitly next step
            vectorField reaction_;

            //- Total of it given to the fluid this step
            vector reactionApplied_;


        // Statistics of the last coupling

            label nGlobal_;
            label nLost_;

            //- Particles removed since the start (they left the mesh)
            label nRemoved_;
            scalar timeDEM_;
            scalar timeMap_;
            scalar timeForces_;
            scalar timeFluid_;

            //- The particle map's communication time at the start of
            //  this coupling
            scalar exchangeStart_;

            //- Wall clock of the fluid solve
            clockTime fluidTimer_;


        //- Writes the particle state with the fields
        autoPtr<regIOobject> writer_;

        //- postProcessing/DEM/<start time>/removedParticles.dat (master,
        //  opened at the first removal)
        autoPtr<OFstream> removedFile_;

        //- postProcessing/DEM/<start time>/momentum.dat (master)
        autoPtr<OFstream> budgetFile_;

        //- postProcessing/DEM/<start time>/coupling.dat (master)
        autoPtr<OFstream> couplingFile_;



        //- What the last write of the state wrote (for the completion
        //  record of the time): restart file, its size and checksum,
        //  grain count, DEM step, checksum of the grains
        dictionary record_;

        //- Largest tag at the last coupling (larger tags are new grains)
        label maxTag_;


    // Private Member Functions

        // Start (DEM.C)

            //- Read the settings of the DEM dictionary; the input's path
            fileName readSettings(const dictionary& couplingDict);

            //- Read the coarse-graining factors (keyword coarseGraining)
            void readCoarseGraining(const dictionary& dict);

            //- Check the factors against LIGGGHTS' particle types
            void checkCoarseGraining() const;

            //- The coarse-graining factor of particle type t
            scalar factor(const label t) const;

            //- The factors as text, for the data files' headers
            string coarseGrainingText() const;

            //- Select the void fraction, drag and force models
            void selectModels(const dictionary& couplingDict);

            //- Start LIGGGHTS with the case's input (from the restart of
            //  the start time if there is one)
            void startLIGGGHTS(const fileName& inputPath);

            //- Start the balancing of LIGGGHTS' decomposition; a restart
            //  continues with its recorded cuts
            void startBalance(const dictionary& demDict);

            //- Check LIGGGHTS' set-up: units and fixes
            void checkInput() const;

            //- Check the CFD time controls against the DEM time step
            void checkTimeStep() const;


        // Particles (DEMParticles.C)

            //- Read this rank's particles from LIGGGHTS, in tag order
            void readParticles();

            //- Stop on particles of a non-positive size or density, or
            //  whose state is not finite
            void checkParticles() const;

            //- Map this rank's particles; count those outside the mesh
            void mapParticles();

            //- Hand the fluid force (in tag order) to LIGGGHTS
            void pushFluidForce(const vectorField& F);

            //- Remove from LIGGGHTS the particles outside the fluid mesh
            void removeLost();

            //- The communication time of this coupling so far
            scalar exchangeTime() const;

            //- Count the grains LIGGGHTS deleted itself (left its box)
            //  since the last coupling, from the count and largest tag then
            void countVanished(const label nBefore, const label maxTagBefore);

            //- The grains' momentum and mass (of the last mapping)
            grainMomentum momentum() const;


        // Coupling (DEM.C)

            //- Advance LIGGGHTS over the steps since the last coupling
            void advanceDEM();

            //- Read, map and count the particles after a DEM run
            void updateParticles(const bool first);

            //- The fluid's particle solid fraction one step further towards
            //  the particles' at the last coupling
            void ramp(volScalarField& particleFraction);

            //- Set the fluid's particle solid fraction after a mapping: the
            //  particles', or on its way to it (couplings every N > 1
            //  steps)
            void setFraction
            (
                volScalarField& particleFraction,
                const bool first
            );

            //- Average the fluid over the particles; their drag coefficient
            void fluidAtParticles(const fluidState&, const volScalarField&);

            //- Stop if the fluid force is held longer than twice a grain's
            //  response time rho_p/K (explicit exchange unstable)
            void checkResponseTime() const;

            //- The fluid force on the particles (drag, then the other
            //  forces), zero for those outside the mesh; the explicit
            //  reaction on the fluid added to reaction_
            tmp<vectorField> fluidForce(const fluidState& fluid);

            //- Hold the force for LIGGGHTS: at once before the first step,
            //  else its mean over the interval at the interval's end
            void holdForce(const vectorField& F);

            //- Hand over the mean fluid force since the last hand-over; the
            //  next step couples
            void handOver();


        // Output and restart (DEMIO.C)

            //- Register the writer of the state with the fields
            void startWriter();

            //- A data file postProcessing/DEM/<start time>/<name> (master)
            autoPtr<OFstream> openData
            (
                const word& name,
                const string& header
            ) const;

            //- Stop if a data file could not be written
            static void checkData(const OFstream& os);

            //- Add a line (time, DEM step, count, tags) to the file of the
            //  grains removed
            void writeRemoved(const int64_t step, const labelList& tags);

            //- Add a line to the grains' momentum budget of the DEM run
            //  just done (lastRun_)
            void writeBudget();

            //- The coupling's log lines and its line of coupling.dat:
            //  counts, exchange totals, timers
            void report
            (
                const vectorField& F,
                const volScalarField& epsP,
                const vector& dragFluid
            );

            //- Write the particles as VTK, and the series of those written
            void writeParticles() const;

            //- Write ParaView's series of the particle files in dir
            void writeSeries(const fileName& dir) const;

            //- Write LIGGGHTS' restart file into the time directory
            void writeRestart();

            //- The case directory (of a serial case too, whatever its name)
            fileName caseRoot() const;

            //- SHA1 of a file's bytes
            static word fileDigest(const fileName& file);

            //- SHA1 of LIGGGHTS' grains (tags, positions, velocities in tag
            //  order), the same on every rank
            word grainsDigest() const;

            //- The LIGGGHTS restart of the start time, checked against its
            //  completion record (empty for an initial state)
            fileName findRestart();

            //- Stop if the restart file differs from its record
            void checkRestartFile
            (
                const fileName& file,
                const dictionary& rec,
                const fileName& recordFile
            ) const;

            //- Check that LIGGGHTS continues the state written at the start
            //  time (after the DEM input ran)
            void checkRestarted(const fileName& restart) const;

            //- Read the fluid's particle solid fraction of the start time (a
            //  restart with couplings every N > 1 steps); false if none
            bool readFraction(volScalarField& particleFraction) const;

public:

    //- Runtime type information
    TypeName("DEM");


    // Constructors

        //- Construct from the mesh and couplingProperties
        DEM(const fvMesh& mesh, const dictionary& couplingDict);


    //- Destructor
    virtual ~DEM() = default;


    // Member Functions

        virtual bool active() const
        {
            return true;
        }

        virtual bool moving() const
        {
            return true;
        }

        //- The void fraction model checks its dictionary itself
        virtual wordList voidFractionKeywords() const
        {
            return wordList();
        }

        virtual bool constrainsDeltaT() const
        {
            return true;
        }

        //- CFD time step as a multiple of the DEM time step; with land,
        //  the steps before the next write time (of a runTime or
        //  adjustable(RunTime) writeControl) or endTime end on it exactly
        //  (the last DEM step of the interval shortened if the DEM step
        //  does not divide what is left).  A step of n DEM steps that
        //  would grow (deltaT above it) by less than one DEM step takes
        //  n + 1 if allowed (the Courant numbers' longest step) permits:
        //  else 20 % more of n < 5 would stay n
        virtual scalar constrainDeltaT
        (
            const scalar deltaT,
            const bool land = true,
            const scalar allowed = 0
        ) const;

        //- The next time after t the steps must end on: endTime, or the
        //  next write time if sooner
        scalar nextLanding(const scalar t) const;

        virtual void advance(volScalarField& particleFraction);

        virtual void setExchange
        (
            const fluidState& fluid,
            const volScalarField& epsP,
            volScalarField& Ksl,
            volVectorField& KslUp
        );

        virtual void afterFluidSolve
        (
            const fluidState& fluid,
            const volScalarField& epsP,
            const volScalarField& Ksl,
            const volVectorField& KslUp
        );

        //- Are the grains, the force handed to them and the fluid's solid
        //  fraction all of the current time (a state a restart continues)?
        virtual bool atCoupling() const;

        //- End the coupling interval: the force so far is handed over
        //  and the next step couples
        virtual void endInterval();

        //- Write the particles (VTK) and LIGGGHTS' restart: called when
        //  the fields are written
        void writeState();

        //- What the last write wrote, for the time's completion record
        virtual dictionary writeRecord() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace particleCouplings
} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
