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

#include "box.H"
#include "checkKeywords.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace solidRegions
{
    defineTypeNameAndDebug(box, 0);
    addToRunTimeSelectionTable(solidRegion, box, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::solidRegions::box::box(const dictionary& dict)
:
    solidRegion(dict)
{
    demVof::checkKeywords(dict, wordList({"type", "min", "max"}));

    const boundBox bb(dict.get<point>("min"), dict.get<point>("max"));
    if (bb.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Region " << dict.name() << ": 'min' must be below 'max'"
            << exit(FatalIOError);
    }
    region_ = convexPolyhedron::box(bb.min(), bb.max());
}


// ************************************************************************* //
