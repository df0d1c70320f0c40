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
    Foam::demVof::particleCouplings::frozenBed

Description
    A bed of particles that do not respond to the fluid: a prescribed
    particle solid fraction moving rigidly at a prescribed velocity, with
    the selected drag law acting on the fluid.  For testing the fluid side
    alone (packed-bed pressure drop, still water over porous beds, liquid
    conservation under a changing void fraction).

    The bed is either
      - a list of boxes, each with its solid fraction, at their position at
        time zero and translated by velocity*t; the solid fraction of a
        cell is the exact volume of its overlap with each box, or
      - the field particleFraction read from the start time (a bed at
        rest).

Usage
    In constant/couplingProperties:
    \verbatim
    particles   frozenBed;

    frozenBed
    {
        diameter    0.005;      // particle diameter [m], required
        velocity    (0 0 0);    // bed velocity [m/s], default (0 0 0)

        // Optional; without it 0/particleFraction is read
        regions
        (
            bed
            {
                min             (0 0 0.1);
                max             (0.1 0.1 0.3);
                solidFraction   0.6;
            }
        );
    }

    drag
    {
        type    ErgunWenYu;
    }
    \endverbatim

SourceFiles
    frozenBed.C

\*---------------------------------------------------------------------------*/

#ifndef particleCouplings_frozenBed_H
#define particleCouplings_frozenBed_H

#include "particleCoupling.H"
#include "dragModel.H"
#include "boundBox.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace particleCouplings
{

/*---------------------------------------------------------------------------*\
                          Class frozenBed Declaration
\*---------------------------------------------------------------------------*/

class frozenBed
:
    public particleCoupling
{
    // Private Data

        //- Particle diameter [m]
        const scalar d_;

        //- Bed velocity [m/s]
        const vector velocity_;

        //- Drag law
        autoPtr<dragModel> drag_;

        //- Boxes at time zero (empty: the bed is read from a field)
        List<boundBox> boxes_;

        //- Solid fraction of each box
        scalarList boxFraction_;

        //- Bounding box of every cell
        List<boundBox> cellBb_;

        //- The bed read from the start time when no boxes are given
        autoPtr<volScalarField> fieldBed_;


    // Private Member Functions

        //- Solid fraction of the boxes translated by shift
        void boxFractions(const vector& shift, scalarField& sp) const;

        //- Read the bed's boxes and their solid fractions
        void readRegions(const dictionary& dict);

        //- Read the bed from the field particleFraction of the start time
        void readField(const dictionary& dict);


public:

    //- Runtime type information
    TypeName("frozenBed");


    // Constructors

        //- Construct from the mesh and couplingProperties
        frozenBed(const fvMesh& mesh, const dictionary& couplingDict);


    //- Destructor
    virtual ~frozenBed() = default;


    // Member Functions

        virtual bool active() const
        {
            return true;
        }

        virtual bool moving() const
        {
            return magSqr(velocity_) > 0;
        }

        virtual void advance(volScalarField& particleFraction);

        virtual void setExchange
        (
            const fluidState& fluid,
            const volScalarField& epsP,
            volScalarField& Ksl,
            volVectorField& KslUp
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace particleCouplings
} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
