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
    Foam::particleForces::addedMass

Description
    Added (virtual) mass, explicit:

        F = C_am rho_f V_p (dU_f/dt - dU_p/dt)

    with the rates of change of the fluid velocity seen by the particle and
    of the particle velocity over the last coupling interval (a particle
    seen for the first time, or new to this rank, has none yet).  The fluid
    receives -F in the next step, so momentum stays balanced.  Optional;
    C_am = 0.5 for a sphere.

    Reference:
    \verbatim
        Maxey, M.R., Riley, J.J. (1983).  Equation of motion for a small
        rigid sphere in a nonuniform flow.  Phys. Fluids 26, 883-889.
    \endverbatim

Usage
    \verbatim
    forces
    {
        addedMass
        {
            Cam     0.5;        // default 0.5, >= 0
        }
    }
    \endverbatim

SourceFiles
    addedMass.C

\*---------------------------------------------------------------------------*/

#ifndef particleForces_addedMass_H
#define particleForces_addedMass_H

#include "particleForce.H"
#include "Map.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace particleForces
{

/*---------------------------------------------------------------------------*\
                          Class addedMass Declaration
\*---------------------------------------------------------------------------*/

class addedMass
:
    public particleForce
{
    // Private Data

        //- Added-mass coefficient
        const scalar Cam_;

        //- Fluid and particle velocities of the last call, by tag
        Map<vector> Uf0_;
        Map<vector> Up0_;


public:

    //- Runtime type information
    TypeName("addedMass");


    // Constructors

        //- Construct from dictionary
        explicit addedMass(const dictionary& dict);


    //- Destructor
    virtual ~addedMass() = default;


    // Member Functions

        virtual void add
        (
            const state& s,
            vectorField& F,
            vectorField& reaction
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace particleForces
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
