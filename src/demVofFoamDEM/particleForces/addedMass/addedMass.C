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
namespace demVof
{
namespace particleForces
{
    defineTypeNameAndDebug(addedMass, 0);
    addToRunTimeSelectionTable(particleForce, addedMass, dictionary);
}
} // End namespace demVof
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::particleForces::addedMass::addedMass(const dictionary& dict)
:
    particleForce(dict),
    Cam_(demVof::readBounded(dict, "Cam", 0.5, 0, 10, true, true)),
    history_()
{
    demVof::checkKeywords(dict, wordList({"Cam"}));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demVof::particleForces::addedMass::add
(
    const state& s,
    vectorField& F,
    vectorField& reaction
)
{
    Map<history> next(2*s.tag.size());

    forAll(s.tag, i)
    {
        const scalar mp = s.rhoP[i]*s.volume[i];
        const scalar ma = Cam_*s.rhoF[i]*s.volume[i];

        // The other fluid forces (added before this one) and gravity
        const vector Fo = F[i] + mp*s.g;

        history h{s.Uf[i], s.Up[i], -Fo, Zero, 0};
        vector DUfDt(Zero);

        const auto last = history_.cfind(s.tag[i]);
        if (last.found() && s.deltaT > 0)
        {
            h = *last;
            DUfDt = (s.Uf[i] - h.Uf)/s.deltaT;
            h.Uf = s.Uf[i];

            if (s.Up[i] != h.Up && h.time > 0)
            {
                // LIGGGHTS moved the grain: what the contacts did over
                // the interval, from its change of velocity
                h.Fc = mp*(s.Up[i] - h.Up)/h.time - h.impulse/h.time;
                h.Up = s.Up[i];
                h.impulse = Zero;
                h.time = 0;
            }
        }

        // The grain's acceleration with the added mass on its inertia
        const vector ap = (Fo + h.Fc + ma*DUfDt)/(mp + ma);
        const vector f = ma*(DUfDt - ap);

        F[i] += f;
        reaction[i] += f;

        h.impulse += s.deltaT*(Fo + f);
        h.time += s.deltaT;
        next.insert(s.tag[i], h);
    }

    history_.transfer(next);
}


// ************************************************************************* //
