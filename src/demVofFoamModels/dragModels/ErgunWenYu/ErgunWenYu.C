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

\*---------------------------------------------------------------------------*/

#include "ErgunWenYu.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace dragModels
{
    defineTypeNameAndDebug(ErgunWenYu, 0);
    addToRunTimeSelectionTable(dragModel, ErgunWenYu, dictionary);
}
} // End namespace demVof
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::dragModels::ErgunWenYu::ErgunWenYu(const dictionary& dict)
:
    dragModel(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::demVof::dragModels::ErgunWenYu::K
(
    const scalar epsP,
    const scalar d,
    const scalar rho,
    const scalar mu,
    const scalar magUr
) const
{
    if (epsP <= 0.8)
    {
        return 150*(1 - epsP)*mu/(epsP*sqr(d)) + 1.75*rho*magUr/d;
    }

    // C_D |U_r| written through C_D Re to stay finite as U_r -> 0
    const scalar Re = epsP*rho*magUr*d/mu;

    return 0.75*mu*CdReSN(Re, 0.43)/(epsP*sqr(d))*pow(epsP, -1.7);
}


// ************************************************************************* //
