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

#include "blendedErgunWenYu.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace dragModels
{
    defineTypeNameAndDebug(blendedErgunWenYu, 0);
    addToRunTimeSelectionTable(dragModel, blendedErgunWenYu, dictionary);
}
} // End namespace demVof
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::dragModels::blendedErgunWenYu::blendedErgunWenYu
(
    const dictionary& dict
)
:
    dragModel(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::demVof::dragModels::blendedErgunWenYu::K
(
    const scalar epsP,
    const scalar d,
    const scalar rho,
    const scalar mu,
    const scalar magUr
) const
{
    const scalar KErgun =
        150*(1 - epsP)*mu/(epsP*sqr(d)) + 1.75*rho*magUr/d;

    const scalar Re = epsP*rho*magUr*d/mu;
    const scalar KWenYu =
        0.75*mu*CdReSN(Re, 0.43)/(epsP*sqr(d))*pow(epsP, -1.7);

    const scalar phi =
        0.5 + ::atan(262.5*(epsP - 0.8))/constant::mathematical::pi;

    return (1 - phi)*KErgun + phi*KWenYu;
}


// ************************************************************************* //
