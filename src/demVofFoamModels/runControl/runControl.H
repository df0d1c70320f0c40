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
    Foam::demVof::runControl

Description
    The run controls of demVofFoam's time loop, beyond OpenFOAM's own:

      - SIGTERM and SIGINT: the time step in progress is finished, written
        complete (fields and, with DEM, the particles and LIGGGHTS'
        restart) and the run stops (a second signal acts as usual);
      - SIGFPE (OpenFOAM traps floating point exceptions): a message in
        plain words of what happened and which written time is intact,
        then OpenFOAM's handler (stack trace, abort);
      - a velocity that is not finite, or above maxVelocity, stops the run
        before anything of the step is written;
      - a fixed deltaT edited in controlDict during the run is used from
        the next step (OpenFOAM's Time would ignore it once set);
      - the liquid volume sum(eps alpha V) and the bounds of alpha, logged
        every step; the resident memory at every write.

Usage
    In system/controlDict, besides OpenFOAM's keywords:
    \table
        Property     | Description                           | Default
        maxAlphaCo   | largest interface Courant number      | 1
        maxVelocity  | largest fluid velocity [m/s]          | 1000
    \endtable

SourceFiles
    runControl.C

\*---------------------------------------------------------------------------*/

#ifndef demVof_runControl_H
#define demVof_runControl_H

#include "demVofTime.H"
#include "solidPhase.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{

/*---------------------------------------------------------------------------*\
                         Class runControl Declaration
\*---------------------------------------------------------------------------*/

class runControl
{
    // Private Data

        demVofTime& runTime_;

        //- The last time written (for the messages on divergence)
        word lastWrite_;

        //- deltaT of controlDict as last read
        scalar dictDeltaT_;

        //- Largest interface Courant number (controlDict maxAlphaCo)
        const scalar maxAlphaCo_;

        //- Largest fluid velocity (controlDict maxVelocity)
        const scalar maxVelocity_;

        //- Liquid volume at the start
        const scalar liquidVolume0_;


public:

    // Constructors

        //- Install the signal handlers; read the controls; the liquid
        //  volume of the start
        runControl
        (
            demVofTime& runTime,
            const volScalarField& eps,
            const volScalarField& alpha
        );

        //- No copy construct
        runControl(const runControl&) = delete;

        //- No copy assignment
        void operator=(const runControl&) = delete;


    // Member Functions

        //- Largest interface Courant number
        scalar maxAlphaCo() const
        {
            return maxAlphaCo_;
        }

        //- Take a fixed deltaT edited in controlDict (a whole multiple of
        //  the DEM time step the solids allow)
        void read(const solidPhase& solids, const bool adjustTimeStep);

        //- The floating point exception message of the new time step
        void beginStep() const;

        //- Stop if the velocity is not finite or above maxVelocity
        void checkDivergence(const volVectorField& U) const;

        //- Log the liquid volume and the bounds of alpha and eps
        void liquidReport
        (
            const volScalarField& alpha,
            const solidPhase& solids
        ) const;

        //- Write (at write times), or write now and stop after a stop
        //  signal; between two couplings the next step couples and is
        //  written
        void writeOrStop(solidPhase& solids);

        //- Log the resident memory now and its peak, the largest of the
        //  ranks
        void reportMemory() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
