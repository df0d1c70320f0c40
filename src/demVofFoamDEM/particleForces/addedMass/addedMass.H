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
    Foam::demVof::particleForces::addedMass

Description
    Added (virtual) mass of a sphere accelerating relative to the fluid,

        F = m_a (DU_f/Dt - dU_p/dt),    m_a = C_am rho_f V_p,

    in a form that stays stable for light grains.  LIGGGHTS integrates
    m_p dU_p/dt = F_o + F_c + F with F held over the coupling interval (F_o:
    the other fluid forces and gravity, F_c: contacts).  With dU_p/dt of the
    last interval the update is a'' = (F_o + F_c - m_a a')/m_p + ..., which
    grows without bound once m_a > m_p (rho_p < C_am rho_f) and oscillates
    undamped at m_a = m_p.  Here the added mass goes onto the grain's
    inertia instead,

        dU_p/dt = (F_o + F_c + m_a DU_f/Dt)/(m_p + m_a),

    with F_o of this step and F_c estimated from the last interval (the
    grain's measured change of velocity less the impulse of every force but
    the contacts; for a grain seen the first time F_c = -F_o, i.e. at rest
    or free: no added mass yet).  The estimate is exact for a free grain;
    for a grain resting on others it drives F to zero (by a factor
    m_a/(m_p + m_a) per interval).  DU_f/Dt is the rate of change of the
    fluid velocity seen by the particle over the last CFD step.  The fluid
    receives -F in the next step, so momentum stays balanced.  Optional;
    C_am = 0.5 for a sphere.  Added after the other forces (it needs them),
    with the gravity of constant/g (LIGGGHTS' must be the same).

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
namespace demVof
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

        //- What is kept of each particle between calls
        struct history
        {
            //- Fluid velocity seen at the last call
            vector Uf;

            //- Particle velocity since it last changed (a coupling)
            vector Up;

            //- Contact force estimated at that change
            vector Fc;

            //- Impulse of the non-contact forces (gravity included) and
            //  the time since then
            vector impulse;
            scalar time;
        };

        //- By tag
        Map<history> history_;


public:

    //- Runtime type information
    TypeName("addedMass");


    // Constructors

        //- Construct from dictionary
        explicit addedMass(const dictionary& dict);


    //- Destructor
    virtual ~addedMass() = default;


    // Member Functions

        //- It depends on the other forces
        virtual bool afterOthers() const
        {
            return true;
        }

        virtual void add
        (
            const state& s,
            vectorField& F,
            vectorField& reaction
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace particleForces
} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
