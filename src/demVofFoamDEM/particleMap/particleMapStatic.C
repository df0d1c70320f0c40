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

Description
    The particles' volume next to static solid.  A smooth spread (the
    kernel) gives volume to every cell centre within its radius, also to a
    cell mostly taken by static solid whose centre lies in the solid: its
    small open part then holds far more than the grains against it do (a
    pile against a porosity slope showed eps_p 0.31 where the geometry
    gives 0.44).  So a cell with static solid receives the part of the
    particle's own sphere it holds (exactly in box cells, else sampled at
    points of equal volume, the point cloud of Liu et al. 2025); the other
    cells keep the spread's weights, and what the spread gave the static
    cells beyond the sphere's share of them goes into the other cells by
    the sphere's share of each.  A grain does not enter the solid
    (LIGGGHTS' wall is the same surface), so its share of a cut cell is in
    the open part: the cut cell's void fraction is the geometric one.

\*---------------------------------------------------------------------------*/

#include "particleMap.H"
#include "volFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
    //- Sampling points across a particle's diameter, for cells that are
    //  not boxes (10: 515 points)
    static const label nPerDiameter = 10;

    //- Static solid fractions below this count as none (round-off of
    //  setSolidFraction's clipping)
    static const scalar staticTolerance = 1e-9;
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{

//- Area of the disc of radius rho about the origin with X <= x, Y <= y
static scalar quadrantArea(const scalar x, const scalar y, const scalar rho)
{
    if (x <= -rho || y <= -rho)
    {
        return 0;
    }

    // Primitive of the half chord s(X) = sqrt(rho^2 - X^2)
    auto S = [rho](scalar X)
    {
        X = min(max(X, -rho), rho);
        const scalar s = ::sqrt(max(sqr(rho) - sqr(X), scalar(0)));
        return 0.5*(X*s + sqr(rho)*asin(X/rho));
    };

    const scalar xe = min(x, rho);
    if (y >= rho)
    {
        return 2*(S(xe) - S(-rho));
    }

    // The chord at X spans (-s, s); below y: min(y, s) + s where s > |y|
    // (|X| < a), else 2 s for y >= 0 and nothing for y < 0
    const scalar a = ::sqrt(sqr(rho) - sqr(y));
    scalar area = 0;

    const scalar lo = -a, hi = min(xe, a);
    if (hi > lo)
    {
        area += y*(hi - lo) + S(hi) - S(lo);
    }
    if (y > 0)
    {
        area += 2*(S(min(xe, -a)) - S(-rho));
        if (xe > a)
        {
            area += 2*(S(xe) - S(a));
        }
    }
    return area;
}


//- Area of the disc of radius rho about the origin in [x0, x1] x [y0, y1]
static scalar rectangleArea
(
    const scalar x0,
    const scalar x1,
    const scalar y0,
    const scalar y1,
    const scalar rho
)
{
    return
        quadrantArea(x1, y1, rho) - quadrantArea(x0, y1, rho)
      - quadrantArea(x1, y0, rho) + quadrantArea(x0, y0, rho);
}


//- Volume of the ball (c, r) in the axis-aligned box bb: the area of its
//  slices integrated in z, by Gauss-Legendre between the heights where a
//  slice's circle passes an edge or a corner of the box's cross-section
static scalar ballBoxVolume(const point& c, const scalar r, const boundBox& bb)
{
    const vector lo(bb.min() - c);
    const vector hi(bb.max() - c);
    const scalar z0 = max(lo.z(), -r);
    const scalar z1 = min(hi.z(), r);
    if (z1 <= z0 || lo.x() >= r || hi.x() <= -r || lo.y() >= r || hi.y() <= -r)
    {
        return 0;
    }

    DynamicList<scalar> cuts(20);
    cuts.append(z0);
    cuts.append(z1);
    auto addCut = [&](const scalar e2)
    {
        if (e2 < sqr(r))
        {
            const scalar h = ::sqrt(sqr(r) - e2);
            if (h > z0 && h < z1) cuts.append(h);
            if (-h > z0 && -h < z1) cuts.append(-h);
        }
    };
    const scalar xs[2] = {lo.x(), hi.x()};
    const scalar ys[2] = {lo.y(), hi.y()};
    for (const scalar ex : xs)
    {
        addCut(sqr(ex));
        for (const scalar ey : ys)
        {
            addCut(sqr(ex) + sqr(ey));
        }
    }
    for (const scalar ey : ys)
    {
        addCut(sqr(ey));
    }
    Foam::sort(cuts);

    // 6-point Gauss-Legendre on [-1, 1]
    static const scalar gx[6] =
    {
        -0.9324695142031521, -0.6612093864662645, -0.2386191860831969,
         0.2386191860831969,  0.6612093864662645,  0.9324695142031521
    };
    static const scalar gw[6] =
    {
        0.1713244923791704, 0.3607615730481386, 0.4679139345726910,
        0.4679139345726910, 0.3607615730481386, 0.1713244923791704
    };

    scalar volume = 0;
    for (label i = 1; i < cuts.size(); ++i)
    {
        const scalar half = 0.5*(cuts[i] - cuts[i-1]);
        const scalar mid = 0.5*(cuts[i] + cuts[i-1]);
        if (half <= 0)
        {
            continue;
        }
        for (label q = 0; q < 6; ++q)
        {
            const scalar z = mid + half*gx[q];
            const scalar rho = ::sqrt(max(sqr(r) - sqr(z), scalar(0)));
            if (rho > 0)
            {
                volume += half*gw[q]
                   *rectangleArea(lo.x(), hi.x(), lo.y(), hi.y(), rho);
            }
        }
    }
    return volume;
}

} // End namespace demVof
} // End namespace Foam


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demVof::particleMap::setStatic()
{
    staticFraction_.clear();
    ballPoints_.clear();
    staticReach_ = 0;

    const volScalarField* soPtr =
        mesh_.findObject<volScalarField>("solidFraction");

    bool any = false;
    if (soPtr && model_.splitsAtStaticSolid())
    {
        const scalarField& so = soPtr->primitiveField();
        forAll(so, celli)
        {
            if (so[celli] > staticTolerance)
            {
                any = true;
                staticReach_ = max
                (
                    staticReach_,
                    0.5*mag(locator_.cellBox(celli).span())
                );
            }
        }
        if (returnReduce(any, orOp<bool>()))
        {
            staticFraction_ = so;
            forAll(staticFraction_, celli)
            {
                if (staticFraction_[celli] <= staticTolerance)
                {
                    staticFraction_[celli] = 0;
                }
            }
        }
    }
    reduce(staticReach_, maxOp<scalar>());

    // (every rank decides alike: the static solid is global)
    cellReach_ = 0;
    if (!staticFraction_.size())
    {
        return;
    }

    // The farthest a cell's centre is from its corners (the cells a sphere
    // may share volume with)
    for (label celli = 0; celli < mesh_.nCells(); ++celli)
    {
        cellReach_ =
            max(cellReach_, 0.5*mag(locator_.cellBox(celli).span()));
    }
    reduce(cellReach_, maxOp<scalar>());

    // Centres of a cubic lattice of nPerDiameter^3 cells over the unit
    // ball's bounding cube, those inside the ball
    DynamicList<point> pts;
    const scalar h = 2.0/nPerDiameter;
    for (label k = 0; k < nPerDiameter; ++k)
    for (label j = 0; j < nPerDiameter; ++j)
    for (label i = 0; i < nPerDiameter; ++i)
    {
        const point u(-1 + (i + 0.5)*h, -1 + (j + 0.5)*h, -1 + (k + 0.5)*h);
        if (magSqr(u) <= 1)
        {
            pts.append(u);
        }
    }
    ballPoints_.transfer(pts);

    Info<< "DEM: static solid in the mesh: cells with static solid receive"
        << " the part of a particle's sphere they hold" << endl;
}


bool Foam::demVof::particleMap::nearStatic
(
    const point& x,
    const scalar r
) const
{
    locator_.cellsNear(x, r + staticReach_, nearCells_);
    for (const label celli : nearCells_)
    {
        if (staticFraction_[celli] > 0)
        {
            return true;
        }
    }
    return false;
}


Foam::scalar Foam::demVof::particleMap::addShares
(
    const point& x,
    const scalar r,
    const label seed,
    const bool ofStatic
) const
{
    const scalar Vp = constant::mathematical::pi/6.0*pow3(2*r);
    DynamicList<label>& cells = (ofStatic ? staticCells_ : freeCells_);
    DynamicList<scalar>& w = (ofStatic ? staticWeights_ : freeWeights_);
    scalar total = 0;

    auto add = [&](const label c, const scalar f)
    {
        accumulate(cells, w, c, f);
        total += f;
    };

    // Box cells (a Cartesian grid): the sphere's volume in each, exactly;
    // other cells by sampling (below)
    bool sample = false;
    for (const label c : nearCells_)
    {
        if ((staticFraction_[c] > 0) != ofStatic)
        {
            continue;
        }
        if (locator_.isBox(c))
        {
            const scalar f = ballBoxVolume(x, r, locator_.cellBox(c))/Vp;
            if (f > 0)
            {
                add(c, f);
            }
        }
        else
        {
            sample = true;
        }
    }

    if (sample)
    {
        const scalar share = 1.0/ballPoints_.size();
        label celli = seed;
        for (const point& u : ballPoints_)
        {
            const label c = locator_.findCell(x + r*u, celli);
            if (c >= 0)
            {
                celli = c;
                if
                (
                    !locator_.isBox(c)
                 && (staticFraction_[c] > 0) == ofStatic
                )
                {
                    add(c, share);
                }
            }
        }
    }

    return total;
}


void Foam::demVof::particleMap::addFreeShares
(
    const pointField& rx,
    const scalarField& rd,
    List<vector>& rStatic
)
{
    // The particles at static solid on any rank (their sphere in a cell
    // with static solid, or their spread reaching one)
    List<scalar> near(rStatic.size());
    forAll(near, j)
    {
        near[j] = (rStatic[j].x() > 0 || rStatic[j].y() > 0 ? 1 : 0);
    }
    reverseSum(near);
    distribute(near);

    forAll(rx, j)
    {
        if (!(near[j] > 0))
        {
            continue;
        }

        const scalar r = 0.5*rd[j];
        freeCells_.clear();
        freeWeights_.clear();
        for (const vector& shift : images_)
        {
            const point xi(rx[j] + shift);
            if (meets(locator_.bounds(), xi, r + cellReach_))
            {
                locator_.cellsNear(xi, r + cellReach_, nearCells_);
                rStatic[j].z() += addShares(xi, r, -1, false);
            }
        }

        rCells_[j].append(freeCells_);
        rWeights_[j].append(freeWeights_);
    }
}


Foam::scalar Foam::demVof::particleMap::removeStatic
(
    DynamicList<label>& cells,
    DynamicList<scalar>& weights
) const
{
    scalar removed = 0;
    label n = 0;
    forAll(cells, k)
    {
        if (staticFraction_[cells[k]] > 0)
        {
            removed += weights[k];
        }
        else
        {
            cells[n] = cells[k];
            weights[n] = weights[k];
            ++n;
        }
    }
    cells.setSize(n);
    weights.setSize(n);
    return removed;
}


bool Foam::demVof::particleMap::splitScales
(
    const scalar spreadFree,
    const vector& sums,
    FixedList<scalar, 3>& scales
)
{
    const scalar inStatic = min(sums.x(), scalar(1));
    const scalar kernelCut = sums.y();
    const scalar freeGeom = sums.z();

    // The cells with static solid take the sphere's share of them; the
    // others what the spread gives them, and what the spread put into
    // the static solid beyond the sphere's share there goes into the
    // others by the sphere's share of them (continuous as the particle
    // moves: no volume jumps to the edge of the spread)
    const scalar kTotal = spreadFree + kernelCut;
    const scalar freePart = max(1 - inStatic, scalar(0));
    const scalar kFree = (kTotal > 0 ? spreadFree/kTotal : 0);
    const scalar missing = freePart - kFree;

    scalar sSpread = 0, sStatic = 1, sFree = 0;
    if (missing < 0)
    {
        sSpread = freePart/spreadFree;
    }
    else if (freeGeom > 0)
    {
        sSpread = (kTotal > 0 ? 1/kTotal : 0);
        sFree = missing/freeGeom;
    }
    else if (spreadFree > 0)
    {
        sSpread = freePart/spreadFree;
    }
    else if (inStatic > 0)
    {
        sStatic = 1/inStatic;
    }
    else
    {
        return false;
    }
    scales = {sSpread, sStatic, sFree};
    return true;
}


void Foam::demVof::particleMap::scaleWeights
(
    const label j,
    const FixedList<scalar, 3>& scales
)
{
    labelList& cells = rCells_[j];
    scalarList& w = rWeights_[j];
    const label nSpread = nParts_[j].first();
    const label nFirst = nSpread + nParts_[j].second();

    // Scaled; the free cells' shares added to their spread weights
    DynamicList<label> c(cells.size());
    DynamicList<scalar> f(cells.size());
    forAll(cells, k)
    {
        const scalar s = scales[k < nSpread ? 0 : (k < nFirst ? 1 : 2)];
        const scalar wk = s*w[k];
        if (!(wk > 0))
        {
            continue;
        }
        if (k >= nFirst)
        {
            accumulate(c, f, cells[k], wk);
        }
        else
        {
            c.append(cells[k]);
            f.append(wk);
        }
    }
    cells.transfer(c);
    w.transfer(f);
}


bool Foam::demVof::particleMap::splitWeights
(
    const label j,
    const scalar spreadFree,
    const vector& sums
)
{
    if (min(sums.x(), scalar(1)) <= 0 && sums.y() <= 0)
    {
        // No static solid at the particle: the spread alone, as always
        if (spreadFree <= 0)
        {
            return false;
        }
        const label nSpread = nParts_[j].first();
        rCells_[j].setSize(nSpread);
        rWeights_[j].setSize(nSpread);
        for (scalar& wk : rWeights_[j])
        {
            wk /= spreadFree;
        }
        return true;
    }

    FixedList<scalar, 3> scales;
    if (!splitScales(spreadFree, sums, scales))
    {
        return false;
    }
    scaleWeights(j, scales);
    return true;
}


// ************************************************************************* //
