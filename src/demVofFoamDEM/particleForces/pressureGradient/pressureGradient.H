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
    Foam::demVof::particleForces::pressureGradient

Description
    The pressure-gradient force F = -V_p grad(p), with grad(p) the total
    pressure gradient as the fluid's momentum equation sees it: in still
    water exactly the buoyancy rho_w g V_p, in air that of the air.  Always
    on (it is what keeps a grain in water from falling as in air); listing
    it in forces is allowed.

    Optionally relaxed from one coupling to the next,
    F = F_old + relaxation (F_new - F_old), relaxation in (0, 1], default 1
    (none).

    Reference:
    \verbatim
        Zhou, Z.Y., Kuang, S.B., Chu, K.W., Yu, A.B. (2010).
        J. Fluid Mech. 661, 482-510 (model A).
    \endverbatim

Usage
    \verbatim
    forces
    {
        pressureGradient
        {
            relaxation  1;      // default 1
        }
    }
    \endverbatim

SourceFiles
    pressureGradient.C

\*---------------------------------------------------------------------------*/

#ifndef particleForces_pressureGradient_H
#define particleForces_pressureGradient_H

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
                       Class pressureGradient Declaration
\*---------------------------------------------------------------------------*/

class pressureGradient
:
    public particleForce
{
    // Private Data

        //- Relaxation factor of the force from one coupling to the next
        const scalar relax_;

        //- The force handed over at the last coupling, by tag
        Map<vector> F0_;


public:

    //- Runtime type information
    TypeName("pressureGradient");


    // Constructors

        //- Construct from dictionary
        explicit pressureGradient(const dictionary& dict);


    //- Destructor
    virtual ~pressureGradient() = default;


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
} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
