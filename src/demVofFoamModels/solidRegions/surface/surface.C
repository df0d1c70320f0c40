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

#include "surface.H"
#include "checkKeywords.H"
#include "addToRunTimeSelectionTable.H"
#include <set>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace solidRegions
{
    defineTypeNameAndDebug(surface, 0);
    addToRunTimeSelectionTable(solidRegion, surface, dictionary);
}
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demVof::solidRegions::surface::checkSurface
(
    const triSurface& surf
) const
{
    // Closed: every edge shared by exactly two triangles
    label nOpen = 0;
    forAll(surf.edgeFaces(), edgei)
    {
        if (surf.edgeFaces()[edgei].size() != 2)
        {
            ++nOpen;
        }
    }
    if (nOpen)
    {
        FatalIOErrorInFunction(dict_)
            << "Surface '" << file_ << "' is not closed: " << nOpen
            << " edges are not shared by exactly two triangles"
            << exit(FatalIOError);
    }

    // Consistently oriented: each edge is gone along in opposite directions
    // by its two triangles (one reversed facet would halve the volume)
    std::set<std::pair<label, label>> directed;
    label nReversed = 0;
    for (const labelledTri& t : surf)
    {
        for (label k = 0; k < 3; ++k)
        {
            if (!directed.insert({t[k], t[(k + 1) % 3]}).second)
            {
                ++nReversed;
            }
        }
    }
    if (nReversed)
    {
        FatalIOErrorInFunction(dict_)
            << "Surface '" << file_ << "' is not consistently oriented: "
            << nReversed << " edges are gone along in the same direction"
            << " by both their triangles (reversed facets). Orient it"
            << " (e.g. surfaceOrient) and run again" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::solidRegions::surface::surface(const dictionary& dict)
:
    solidRegion(dict),
    file_()
{
    demVof::checkKeywords(dict, wordList({"type", "file"}));

    file_ = dict.get<fileName>("file").expand();
    if (!isFile(file_))
    {
        FatalIOErrorInFunction(dict)
            << "Surface file '" << file_ << "' (keyword 'file' in "
            << dict.name() << ") not found" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demVof::solidRegions::surface::add
(
    const fvMesh& mesh,
    const List<boundBox>& cellBoxes,
    scalarField& so
) const
{
    const triSurface surf(file_);
    checkSurface(surf);
    const pointField& pts = surf.points();

    // Orientation from the signed volume
    scalar sixV = 0;
    for (const labelledTri& t : surf)
    {
        sixV += pts[t[0]] & (pts[t[1]] ^ pts[t[2]]);
    }
    const scalar orient = (sixV >= 0) ? 1 : -1;

    Info<< "    closed surface " << file_ << ": " << surf.size()
        << " triangles, volume " << mag(sixV)/6 << endl;

    const scalarField& V = mesh.V();
    List<convexPolyhedron::halfSpace> column;
    for (const labelledTri& t : surf)
    {
        const label sign = convexPolyhedron::columnBelow
        (
            pts[t[0]], pts[t[1]], pts[t[2]], column
        );
        if (sign == 0)
        {
            continue;
        }

        // Only cells under the triangle's footprint can be cut
        const boundBox tbb(pointField({pts[t[0]], pts[t[1]], pts[t[2]]}));
        forAll(cellBoxes, celli)
        {
            const boundBox& bb = cellBoxes[celli];
            if
            (
                bb.min().x() < tbb.max().x() && bb.max().x() > tbb.min().x()
             && bb.min().y() < tbb.max().y() && bb.max().y() > tbb.min().y()
             && bb.min().z() < tbb.max().z()
            )
            {
                so[celli] +=
                    orient*sign
                   *convexPolyhedron::cellVolumeInside(mesh, celli, column)
                   /V[celli];
            }
        }
    }
}


// ************************************************************************* //
