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

#include "convexPolyhedron.H"
#include "SortableList.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::convexPolyhedron::convexPolyhedron
(
    const point& a,
    const point& b,
    const point& c,
    const point& d
)
:
    faces_(4)
{
    // Orient so that (b - a) x (c - a) points away from d
    const bool flip = (((b - a) ^ (c - a)) & (d - a)) > 0;

    const point& p1 = flip ? c : b;
    const point& p2 = flip ? b : c;

    faces_.append(DynamicList<point>({a, p1, p2}));
    faces_.append(DynamicList<point>({a, d, p1}));
    faces_.append(DynamicList<point>({p1, d, p2}));
    faces_.append(DynamicList<point>({p2, d, a}));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::DynamicList<Foam::point> Foam::demVof::convexPolyhedron::clipFace
(
    const DynamicList<point>& f,
    const halfSpace& hs,
    DynamicList<point>& capPoints,
    bool& outside
)
{
    DynamicList<point> clipped(f.size() + 2);

    forAll(f, i)
    {
        const point& a = f[i];
        const point& b = f[f.fcIndex(i)];
        const scalar da = (hs.n & a) - hs.d;
        const scalar db = (hs.n & b) - hs.d;

        if (da <= 0)
        {
            clipped.append(a);
            if (da == 0)
            {
                capPoints.append(a);
            }
        }
        else
        {
            outside = true;
        }

        if ((da < 0 && db > 0) || (da > 0 && db < 0))
        {
            const point x = a + (da/(da - db))*(b - a);
            clipped.append(x);
            capPoints.append(x);
        }
    }
    return clipped;
}


void Foam::demVof::convexPolyhedron::addCap
(
    const DynamicList<point>& capPoints,
    const halfSpace& hs
)
{
    point centre = Zero;
    for (const point& p : capPoints)
    {
        centre += p;
    }
    centre /= capPoints.size();

    const vector nHat = hs.n/mag(hs.n);
    vector e1 = capPoints[0] - centre;
    e1 -= (e1 & nHat)*nHat;
    forAll(capPoints, i)
    {
        if (magSqr(e1) > 0)
        {
            break;
        }
        e1 = capPoints[i] - centre;
        e1 -= (e1 & nHat)*nHat;
    }
    if (magSqr(e1) == 0)
    {
        return;
    }
    e1 /= mag(e1);
    const vector e2 = nHat ^ e1;

    SortableList<scalar> angle(capPoints.size());
    forAll(capPoints, i)
    {
        const vector r = capPoints[i] - centre;
        angle[i] = ::atan2(r & e2, r & e1);
    }
    angle.sort();

    DynamicList<point> cap(capPoints.size());
    for (const label i : angle.indices())
    {
        cap.append(capPoints[i]);
    }
    faces_.append(std::move(cap));
}


void Foam::demVof::convexPolyhedron::clip(const halfSpace& hs)
{
    if (faces_.empty())
    {
        return;
    }

    DynamicList<DynamicList<point>> kept(faces_.size() + 1);
    DynamicList<point> capPoints;
    bool anyOutside = false;

    for (const DynamicList<point>& f : faces_)
    {
        DynamicList<point> clipped(clipFace(f, hs, capPoints, anyOutside));
        if (clipped.size() >= 3)
        {
            kept.append(std::move(clipped));
        }
    }

    if (!anyOutside)
    {
        return;
    }

    faces_.transfer(kept);

    if (faces_.empty() || capPoints.size() < 3)
    {
        if (faces_.size() < 4)
        {
            faces_.clear();
        }
        return;
    }

    addCap(capPoints, hs);
}


Foam::scalar Foam::demVof::convexPolyhedron::volume() const
{
    if (faces_.empty())
    {
        return 0;
    }

    // Reference point: any vertex (exact for a closed surface)
    const point& r = faces_[0][0];

    scalar sixV = 0;
    for (const DynamicList<point>& f : faces_)
    {
        const vector a = f[0] - r;
        for (label i = 1; i + 1 < f.size(); ++i)
        {
            sixV += a & ((f[i] - r) ^ (f[i+1] - r));
        }
    }

    return max(sixV/6, scalar(0));
}


Foam::scalar Foam::demVof::convexPolyhedron::cellVolumeInside
(
    const primitiveMesh& mesh,
    const label celli,
    const UList<halfSpace>& region
)
{
    const point& cc = mesh.cellCentres()[celli];
    const cell& c = mesh.cells()[celli];
    const pointField& pts = mesh.points();

    scalar vol = 0;

    for (const label facei : c)
    {
        const face& f = mesh.faces()[facei];
        const point& fc = mesh.faceCentres()[facei];

        forAll(f, i)
        {
            convexPolyhedron tet
            (
                cc, fc, pts[f[i]], pts[f[f.fcIndex(i)]]
            );

            for (const halfSpace& hs : region)
            {
                tet.clip(hs);
                if (tet.empty())
                {
                    break;
                }
            }

            vol += tet.volume();
        }
    }

    return vol;
}


Foam::List<Foam::demVof::convexPolyhedron::halfSpace>
Foam::demVof::convexPolyhedron::box
(
    const point& minPt,
    const point& maxPt
)
{
    List<halfSpace> hs(6);
    hs[0] = halfSpace(vector(-1, 0, 0), minPt);
    hs[1] = halfSpace(vector(0, -1, 0), minPt);
    hs[2] = halfSpace(vector(0, 0, -1), minPt);
    hs[3] = halfSpace(vector(1, 0, 0), maxPt);
    hs[4] = halfSpace(vector(0, 1, 0), maxPt);
    hs[5] = halfSpace(vector(0, 0, 1), maxPt);
    return hs;
}


Foam::label Foam::demVof::convexPolyhedron::columnBelow
(
    const point& a,
    const point& b,
    const point& c,
    List<halfSpace>& region
)
{
    const vector n = (b - a) ^ (c - a);

    if (n.z() == 0)
    {
        region.clear();
        return 0;
    }

    const label sign = (n.z() > 0) ? 1 : -1;

    // Counter-clockwise order seen from above
    const point& p0 = a;
    const point& p1 = (sign > 0) ? b : c;
    const point& p2 = (sign > 0) ? c : b;

    region.setSize(4);

    // Below the triangle's plane: normal pointing up
    region[0] = halfSpace(sign*n, a);

    // Vertical side planes, outward normals of the projected triangle
    const point q[3] = {p0, p1, p2};
    for (label i = 0; i < 3; ++i)
    {
        const vector edge = q[(i + 1) % 3] - q[i];
        region[i + 1] = halfSpace(vector(edge.y(), -edge.x(), 0), q[i]);
    }

    return sign;
}


// ************************************************************************* //
