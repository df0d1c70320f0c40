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
namespace demVof
{
namespace particleForces
{
    defineTypeNameAndDebug(pressureGradient, 0);
    addToRunTimeSelectionTable(particleForce, pressureGradient, dictionary);
}
} // End namespace demVof
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::particleForces::pressureGradient::pressureGradient
(
    const dictionary& dict
)
:
    particleForce(dict),
    relax_(demVof::readBounded(dict, "relaxation", 1, 0, 1, false, true)),
    F0_()
{
    demVof::checkKeywords(dict, wordList({"relaxation"}));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demVof::particleForces::pressureGradient::add
(
    const state& s,
    vectorField& F,
    vectorField&
)
{
    Map<vector> F0(2*s.tag.size());

    forAll(s.tag, i)
    {
        vector f = -s.volume[i]*s.gradp[i];

        const auto old = F0_.cfind(s.tag[i]);
        if (old.found() && relax_ < 1)
        {
            f = *old + relax_*(f - *old);
        }

        F0.insert(s.tag[i], f);
        F[i] += f;
    }

    F0_.transfer(F0);
}


// ************************************************************************* //
