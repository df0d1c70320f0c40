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

#include "addedMass.H"
#include "checkKeywords.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace particleForces
{
    defineTypeNameAndDebug(addedMass, 0);
    addToRunTimeSelectionTable(particleForce, addedMass, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleForces::addedMass::addedMass(const dictionary& dict)
:
    particleForce(dict),
    Cam_(demVof::readBounded(dict, "Cam", 0.5, 0, 10, true, true)),
    Uf0_(),
    Up0_()
{
    demVof::checkKeywords(dict, wordList({"Cam"}));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleForces::addedMass::add
(
    const state& s,
    vectorField& F,
    vectorField& reaction
)
{
    Map<vector> Uf(2*s.tag.size());
    Map<vector> Up(2*s.tag.size());

    forAll(s.tag, i)
    {
        const label t = s.tag[i];
        Uf.insert(t, s.Uf[i]);
        Up.insert(t, s.Up[i]);

        const auto uf0 = Uf0_.cfind(t);
        const auto up0 = Up0_.cfind(t);

        if (uf0.found() && up0.found() && s.deltaT > 0)
        {
            const vector f =
                Cam_*s.rhoF[i]*s.volume[i]
               *((s.Uf[i] - *uf0) - (s.Up[i] - *up0))/s.deltaT;

            F[i] += f;
            reaction[i] += f;
        }
    }

    Uf0_.transfer(Uf);
    Up0_.transfer(Up);
}


// ************************************************************************* //
