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

#include "solidRegion.H"
#include "checkKeywords.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
    defineTypeNameAndDebug(solidRegion, 0);
    defineRunTimeSelectionTable(solidRegion, dictionary);
}
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::demVof::convexPolyhedron::halfSpace
Foam::demVof::solidRegion::readHalfSpace(const dictionary& dict)
{
    demVof::checkKeywords(dict, wordList({"type", "point", "normal"}));

    const vector n(dict.get<vector>("normal"));
    if (mag(n) < VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'normal' in " << dict.name() << " is a zero vector"
            << exit(FatalIOError);
    }

    // Solid where (x - p).n <= 0
    return convexPolyhedron::halfSpace(n, dict.get<point>("point"));
}


void Foam::demVof::solidRegion::addConvex
(
    const fvMesh& mesh,
    const List<boundBox>& cellBoxes,
    const UList<convexPolyhedron::halfSpace>& region,
    const scalar sign,
    scalarField& so
)
{
    const scalarField& V = mesh.V();

    forAll(so, celli)
    {
        // Cheap rejection: the cell's box wholly outside one half-space
        const pointField corners(cellBoxes[celli].points());

        bool outside = false;
        bool inside = true;
        for (const convexPolyhedron::halfSpace& hs : region)
        {
            scalar dMin = GREAT, dMax = -GREAT;
            for (const point& c : corners)
            {
                const scalar d = (hs.n & c) - hs.d;
                dMin = min(dMin, d);
                dMax = max(dMax, d);
            }
            if (dMin > 0)
            {
                outside = true;
                break;
            }
            if (dMax > 0)
            {
                inside = false;
            }
        }

        if (outside)
        {
            continue;
        }

        if (inside)
        {
            so[celli] += sign;
        }
        else
        {
            so[celli] +=
                sign
               *convexPolyhedron::cellVolumeInside(mesh, celli, region)
               /V[celli];
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::solidRegion::solidRegion(const dictionary& dict)
:
    dict_(dict),
    region_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demVof::solidRegion::add
(
    const fvMesh& mesh,
    const List<boundBox>& cellBoxes,
    scalarField& so
) const
{
    addConvex(mesh, cellBoxes, region_, 1, so);
}


// ************************************************************************* //
