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

Class
    Foam::demVof::convexPolyhedron

Description
    A convex polyhedron held as outward-oriented planar polygons, clipped
    exactly by half-spaces.  Used to compute the volume of a mesh cell (cut
    into the tetrahedra of OpenFOAM's own volume decomposition, so that a
    cell wholly inside gives exactly mesh.V()) that lies inside a region
    bounded by planes: half-spaces, boxes, and the vertical columns of the
    triangles of a closed surface.

SourceFiles
    convexPolyhedron.C

\*---------------------------------------------------------------------------*/

#ifndef convexPolyhedron_H
#define convexPolyhedron_H

#include "DynamicList.H"
#include "point.H"
#include "plane.H"
#include "primitiveMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{

/*---------------------------------------------------------------------------*\
                       Class convexPolyhedron Declaration
\*---------------------------------------------------------------------------*/

class convexPolyhedron
{
public:

    //- A half-space n.x <= d (n need not be normalised)
    struct halfSpace
    {
        vector n;
        scalar d;

        halfSpace() = default;
        halfSpace(const vector& normal, const point& p)
        :
            n(normal),
            d(normal & p)
        {}
    };


private:

    // Private Data

        //- Faces, each an outward-oriented planar convex polygon
        DynamicList<DynamicList<point>> faces_;


    // Private Member Functions

        //- The part of face f with n.x <= d; the points on the plane are
        //  added to capPoints; outside is set if a point is beyond it
        static DynamicList<point> clipFace
        (
            const DynamicList<point>& f,
            const halfSpace& hs,
            DynamicList<point>& capPoints,
            bool& outside
        );

        //- Close the clipped polyhedron with the cap polygon in the plane,
        //  its points ordered by angle about its centre so that its area
        //  vector points along +n (out of the kept part)
        void addCap(const DynamicList<point>& capPoints, const halfSpace& hs);


public:

    // Constructors

        //- Construct empty
        convexPolyhedron() = default;

        //- Construct the tetrahedron a b c d (any orientation)
        convexPolyhedron
        (
            const point& a,
            const point& b,
            const point& c,
            const point& d
        );


    // Member Functions

        //- True if no face is left
        bool empty() const
        {
            return faces_.empty();
        }

        //- Keep the part with n.x <= d
        void clip(const halfSpace& hs);

        //- Volume by the divergence theorem
        scalar volume() const;


    // Static Functions

        //- Volume of cell celli of mesh inside the intersection of the
        //  half-spaces, from the tetrahedra (cell centre, face centre, edge)
        static scalar cellVolumeInside
        (
            const primitiveMesh& mesh,
            const label celli,
            const UList<halfSpace>& region
        );

        //- The six half-spaces of an axis-aligned box
        static List<halfSpace> box(const point& minPt, const point& maxPt);

        //- Signed half-spaces of the vertical (z) column below triangle
        //  a b c: returns +1 or -1 (the sign of the triangle's upward
        //  normal component, for outward-oriented closed surfaces) or 0 for
        //  a vertical triangle, which adds nothing
        static label columnBelow
        (
            const point& a,
            const point& b,
            const point& c,
            List<halfSpace>& region
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
