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

Application
    setSolidFraction

Group
    grpPreProcessingUtilities

Description
    Sets the static solid fraction s_o = V_o/V of every cell (the paper's
    immovable solid, e.g. a slope inside a Cartesian grid) from geometry,
    exactly: each cell is cut into the tetrahedra of OpenFOAM's own volume
    decomposition and each tetrahedron is clipped by the planes bounding the
    solid, so that the solid volume is exact to round-off for plane-faced
    solids.

    Writes <startTime>/solidFraction, and the cellSets fluidCells (open
    fraction at least minOpenFraction) and solidCells (the rest).  Remove
    the solid cells from the mesh with

        subsetMesh -overwrite fluidCells -patch <wallPatch>

    Solid regions (their solid fractions add up, capped at 1; regions
    should not overlap):
      - halfSpace: solid where (x - point) . normal <= 0, i.e. normal is
        the outward normal of the solid;
      - convex: the intersection of several such half-spaces;
      - box: an axis-aligned box;
      - surface: the inside of a closed triangulated surface (STL, OBJ...),
        from the signed vertical columns below its triangles.

Usage
    setSolidFraction [-dict file]

    system/setSolidFractionDict:
    \verbatim
    minOpenFraction 0.01;       // default 0.01

    regions
    (
        slope
        {
            type    halfSpace;
            point   (0.127 0 0.5);
            normal  (-1 0 1);
        }
        block
        {
            type    box;
            min     (1 0 0);
            max     (1.2 0.1 0.1);
        }
        pile
        {
            type    surface;
            file    "constant/triSurface/pile.stl";
        }
    );
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "triSurface.H"
#include <set>
#include "cellSet.H"
#include "convexPolyhedron.H"
#include "checkKeywords.H"
#include "zeroGradientFvPatchFields.H"

typedef convexPolyhedron::halfSpace halfSpace;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

// Bounding box of every cell
List<boundBox> cellBoxes(const fvMesh& mesh)
{
    List<boundBox> bbs(mesh.nCells());
    forAll(bbs, celli)
    {
        bbs[celli] =
            boundBox(mesh.cells()[celli].points(mesh.faces(), mesh.points()), false);
    }
    return bbs;
}


halfSpace readHalfSpace(const dictionary& dict)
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
    return halfSpace(n, dict.get<point>("point"));
}


// Add the solid fraction of the convex region to every cell
void addConvex
(
    const fvMesh& mesh,
    const List<boundBox>& bbs,
    const UList<halfSpace>& region,
    const scalar sign,
    scalarField& so
)
{
    const scalarField& V = mesh.V();

    forAll(so, celli)
    {
        // Cheap rejection: the cell's box wholly outside one half-space
        const boundBox& bb = bbs[celli];
        const pointField corners(bb.points());

        bool outside = false;
        bool inside = true;
        for (const halfSpace& hs : region)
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


void addSurface
(
    const fvMesh& mesh,
    const List<boundBox>& bbs,
    const dictionary& dict,
    scalarField& so
)
{
    demVof::checkKeywords(dict, wordList({"type", "file"}));

    const fileName file(dict.get<fileName>("file").expand());

    if (!isFile(file))
    {
        FatalIOErrorInFunction(dict)
            << "Surface file '" << file << "' (keyword 'file' in "
            << dict.name() << ") not found" << exit(FatalIOError);
    }

    const triSurface surf(file);
    const pointField& pts = surf.points();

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
        FatalIOErrorInFunction(dict)
            << "Surface '" << file << "' is not closed: " << nOpen
            << " edges are not shared by exactly two triangles"
            << exit(FatalIOError);
    }

    // Consistently oriented: each edge is gone along in opposite directions
    // by its two triangles (one reversed facet would halve the volume)
    {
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
            FatalIOErrorInFunction(dict)
                << "Surface '" << file << "' is not consistently oriented: "
                << nReversed << " edges are gone along in the same direction"
                << " by both their triangles (reversed facets). Orient it"
                << " (e.g. surfaceOrient) and run again" << exit(FatalIOError);
        }
    }

    // Orientation from the signed volume
    scalar sixV = 0;
    for (const labelledTri& t : surf)
    {
        sixV += pts[t[0]] & (pts[t[1]] ^ pts[t[2]]);
    }
    const scalar orient = (sixV >= 0) ? 1 : -1;

    Info<< "    closed surface " << file << ": " << surf.size()
        << " triangles, volume " << mag(sixV)/6 << endl;

    List<halfSpace> column;
    for (const labelledTri& t : surf)
    {
        const label sign =
            convexPolyhedron::columnBelow
            (
                pts[t[0]], pts[t[1]], pts[t[2]], column
            );

        if (sign == 0)
        {
            continue;
        }

        // Only cells under the triangle's footprint can be cut
        const boundBox tbb(pointField({pts[t[0]], pts[t[1]], pts[t[2]]}));
        const scalarField& V = mesh.V();

        forAll(bbs, celli)
        {
            const boundBox& bb = bbs[celli];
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


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Set the static solid fraction field solidFraction exactly from"
        " half-spaces, boxes and closed surfaces"
    );

    argList::addOption("dict", "file", "Alternative setSolidFractionDict");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const word dictName("setSolidFractionDict");
    #include "setSystemMeshDictionaryIO.H"

    Info<< "Reading " << dictIO.objectPath() << nl << endl;
    IOdictionary dict(dictIO);

    demVof::checkKeywords(dict, wordList({"regions", "minOpenFraction"}));

    const scalar minOpen =
        demVof::readBounded(dict, "minOpenFraction", 0.01, 0, 1, true, false);

    const List<boundBox> bbs(cellBoxes(mesh));

    scalarField so(mesh.nCells(), Zero);

    const PtrList<dictionary> regions(demVof::readNamedDicts(dict, "regions"));

    for (const dictionary& r : regions)
    {
        const word type(r.get<word>("type"));

        Info<< "Region " << r.dictName() << ": " << type << endl;

        const scalar before = gSum(so*mesh.V().field());

        if (type == "halfSpace")
        {
            addConvex(mesh, bbs, List<halfSpace>(1, readHalfSpace(r)), 1, so);
        }
        else if (type == "convex")
        {
            demVof::checkKeywords(r, wordList({"type", "planes"}));

            const PtrList<dictionary> planes(r.lookup("planes"));
            List<halfSpace> region(planes.size());
            forAll(planes, i)
            {
                region[i] = readHalfSpace(planes[i]);
            }
            addConvex(mesh, bbs, region, 1, so);
        }
        else if (type == "box")
        {
            demVof::checkKeywords(r, wordList({"type", "min", "max"}));

            const boundBox bb(r.get<point>("min"), r.get<point>("max"));
            if (bb.empty())
            {
                FatalIOErrorInFunction(r)
                    << "Region " << r.name() << ": 'min' must be below 'max'"
                    << exit(FatalIOError);
            }
            addConvex
            (
                mesh, bbs, convexPolyhedron::box(bb.min(), bb.max()), 1, so
            );
        }
        else if (type == "surface")
        {
            addSurface(mesh, bbs, r, so);
        }
        else
        {
            FatalIOErrorInFunction(r)
                << "Unknown region type '" << type << "' (keyword 'type' in "
                << r.name() << ")" << nl
                << "Valid types are : (halfSpace convex box surface)"
                << exit(FatalIOError);
        }

        const scalar added = gSum(so*mesh.V().field()) - before;
        if (!(added > 1e-12*gSum(mesh.V().field())))
        {
            FatalIOErrorInFunction(r)
                << "Region " << r.name() << " (type " << type << ") puts no"
                << " solid into the mesh: it lies outside the mesh bounds "
                << boundBox(mesh.points(), true) << " (a surface in"
                << " millimetres? OpenFOAM's lengths are metres)"
                << exit(FatalIOError);
        }
    }

    // Round-off outside [0, 1] from adding cut volumes
    so = max(min(so, scalar(1)), scalar(0));

    volScalarField solidFraction
    (
        IOobject
        (
            "solidFraction",
            runTime.timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    );

    cellSet fluidCells(mesh, "fluidCells", mesh.nCells()/2 + 1);
    cellSet solidCells(mesh, "solidCells", mesh.nCells()/10 + 1);

    scalar solidVolume = 0;
    scalar removedOpenVolume = 0;
    label nCut = 0;
    forAll(so, celli)
    {
        solidVolume += so[celli]*mesh.V()[celli];
        if (so[celli] > 0)
        {
            ++nCut;
        }

        if (1 - so[celli] >= minOpen)
        {
            fluidCells.insert(celli);
            solidFraction[celli] = so[celli];
        }
        else
        {
            solidCells.insert(celli);
            solidFraction[celli] = 1;
            removedOpenVolume += (1 - so[celli])*mesh.V()[celli];
        }
    }
    solidFraction.correctBoundaryConditions();

    reduce(solidVolume, sumOp<scalar>());
    reduce(removedOpenVolume, sumOp<scalar>());

    Info<< nl << "Solid volume " << solidVolume << " m^3 in "
        << returnReduce(nCut, sumOp<label>()) << " cells; "
        << returnReduce(solidCells.size(), sumOp<label>())
        << " cells with open fraction below " << minOpen
        << " are solid (open volume given up " << removedOpenVolume
        << " m^3)" << endl;

    Info<< "Writing " << solidFraction.objectPath() << ", cellSets "
        << fluidCells.name() << " and " << solidCells.name() << endl;

    solidFraction.write();
    fluidCells.write();
    solidCells.write();

    Info<< nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
