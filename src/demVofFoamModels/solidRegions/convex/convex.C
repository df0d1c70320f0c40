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

#include "convex.H"
#include "checkKeywords.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace solidRegions
{
    defineTypeNameAndDebug(convex, 0);
    addToRunTimeSelectionTable(solidRegion, convex, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::solidRegions::convex::convex(const dictionary& dict)
:
    solidRegion(dict)
{
    demVof::checkKeywords(dict, wordList({"type", "planes"}));

    const PtrList<dictionary> planes(dict.lookup("planes"));
    region_.setSize(planes.size());
    forAll(planes, i)
    {
        region_[i] = readHalfSpace(planes[i]);
    }
}


// ************************************************************************* //
