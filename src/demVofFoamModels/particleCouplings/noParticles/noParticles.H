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
    Foam::demVof::particleCouplings::noParticles

Description
    No moving solid: demVofFoam runs as a (porous, if a static solid
    fraction is given) two-phase VOF solver.  The default.

Usage
    In constant/couplingProperties (or with no such file):
    \verbatim
    particles   none;
    \endverbatim

SourceFiles
    noParticles.C

\*---------------------------------------------------------------------------*/

#ifndef particleCouplings_noParticles_H
#define particleCouplings_noParticles_H

#include "particleCoupling.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace particleCouplings
{

/*---------------------------------------------------------------------------*\
                         Class noParticles Declaration
\*---------------------------------------------------------------------------*/

class noParticles
:
    public particleCoupling
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        //- Construct from the mesh and couplingProperties
        noParticles(const fvMesh& mesh, const dictionary& couplingDict);


    //- Destructor
    virtual ~noParticles() = default;


    // Member Functions

        virtual bool active() const
        {
            return false;
        }

        virtual bool moving() const
        {
            return false;
        }

        virtual void advance(volScalarField&)
        {}

        virtual void setExchange
        (
            const fluidState&,
            const volScalarField&,
            volScalarField&,
            volVectorField&
        )
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace particleCouplings
} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
