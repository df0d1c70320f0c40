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

#include "pressureGradient.H"
#include "checkKeywords.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace particleForces
{
    defineTypeNameAndDebug(pressureGradient, 0);
    addToRunTimeSelectionTable(particleForce, pressureGradient, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleForces::pressureGradient::pressureGradient
(
    const dictionary& dict
)
:
    particleForce(dict)
{
    demVof::checkKeywords(dict, wordList());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleForces::pressureGradient::add
(
    const state& s,
    vectorField& F,
    vectorField&
)
{
    F -= s.volume*s.gradp;
}


// ************************************************************************* //
