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
    Foam::demVof::fluidState

Description
    Read-only view of the fluid fields a particle coupling needs: the
    intrinsic velocity, the local mixture density and dynamic viscosity
    (so that a grain in the air and a grain in the water each feel their
    own fluid), the total pressure gradient as the momentum equation sees
    it, the liquid fraction and gravity.

\*---------------------------------------------------------------------------*/

#ifndef fluidState_H
#define fluidState_H

#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{

/*---------------------------------------------------------------------------*\
                         Class fluidState Declaration
\*---------------------------------------------------------------------------*/

struct fluidState
{
    //- Intrinsic (interstitial) fluid velocity [m/s]
    const volVectorField& U;

    //- Mixture density [kg/m^3]
    const volScalarField& rho;

    //- Mixture dynamic viscosity [Pa s]
    const volScalarField& mu;

    //- Gradient of the total pressure p [Pa/m], consistent with the
    //  face forces of the momentum equation
    const volVectorField& gradp;

    //- Liquid fraction
    const volScalarField& alpha;

    //- Gravity [m/s^2]
    const vector g;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
