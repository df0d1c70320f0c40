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

#include "DiFelice.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace dragModels
{
    defineTypeNameAndDebug(DiFelice, 0);
    addToRunTimeSelectionTable(dragModel, DiFelice, dictionary);
}
} // End namespace demVof
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::dragModels::DiFelice::DiFelice(const dictionary& dict)
:
    dragModel(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::demVof::dragModels::DiFelice::K
(
    const scalar epsP,
    const scalar d,
    const scalar rho,
    const scalar mu,
    const scalar magUr
) const
{
    // Re floored so that log10 stays finite; C_D0 Re stays finite at 0
    const scalar Re = max(epsP*rho*magUr*d/mu, VSMALL);
    const scalar chi = 3.7 - 0.65*::exp(-0.5*sqr(1.5 - ::log10(Re)));
    const scalar Cd0Re = sqr(0.63*::sqrt(Re) + 4.8);

    // 3/4 C_D0 rho eps^(3-chi) |U_r|/d with C_D0 |U_r| = C_D0 Re mu/(eps rho d)
    return 0.75*mu*Cd0Re*pow(epsP, 2 - chi)/sqr(d);
}


// ************************************************************************* //
