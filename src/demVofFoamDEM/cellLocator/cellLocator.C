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

#include "cellLocator.H"
#include "cellBoxes.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::demVof::cellLocator::bin(const point& p) const
{
    label idx[3];
    for (direction k = 0; k < 3; ++k)
    {
        const scalar s = (p[k] - bb_.min()[k])/binSize_[k];
        if (s < 0 || s > nBins_[k])
        {
            return -1;
        }
        idx[k] = min(label(s), nBins_[k] - 1);
    }
    return idx[0] + nBins_[0]*(idx[1] + nBins_[1]*idx[2]);
}


bool Foam::demVof::cellLocator::inCell(const point& p, const label celli) const
{
    const boundBox& cbb = cellBb_[celli];
    if (!cbb.contains(p))
    {
        return false;
    }
    if (isBox_[celli])
    {
        return true;
    }
    return mesh_.pointInCell(p, celli, polyMesh::FACE_DIAG_TRIS);
}


void Foam::demVof::cellLocator::sizeBins()
{
    // About one cell per bin, along each direction in proportion to the
    // mean cell extent
    const vector span = bb_.span();
    vector meanCell(Zero);
    for (const boundBox& cbb : cellBb_)
    {
        meanCell += cbb.span();
    }
    meanCell /= mesh_.nCells();

    for (direction k = 0; k < 3; ++k)
    {
        nBins_[k] = max(label(1), label(span[k]/max(meanCell[k], VSMALL)));
        binSize_[k] = max(span[k], VSMALL)/nBins_[k];
    }
}


Foam::labelList Foam::demVof::cellLocator::binsOf
(
    const boundBox& cbb
) const
{
    label lo[3], hi[3];
    for (direction k = 0; k < 3; ++k)
    {
        lo[k] = label((cbb.min()[k] - bb_.min()[k])/binSize_[k]);
        hi[k] = label((cbb.max()[k] - bb_.min()[k])/binSize_[k]);
        lo[k] = max(label(0), min(lo[k], nBins_[k] - 1));
        hi[k] = max(label(0), min(hi[k], nBins_[k] - 1));
    }

    labelList bins
    (
        (hi[0] - lo[0] + 1)*(hi[1] - lo[1] + 1)*(hi[2] - lo[2] + 1)
    );
    label n = 0;
    for (label k = lo[2]; k <= hi[2]; ++k)
    for (label j = lo[1]; j <= hi[1]; ++j)
    for (label i = lo[0]; i <= hi[0]; ++i)
    {
        bins[n++] = i + nBins_[0]*(j + nBins_[1]*k);
    }
    return bins;
}


void Foam::demVof::cellLocator::fillBins()
{
    // Count, then fill
    const label nBins = nBins_[0]*nBins_[1]*nBins_[2];
    labelList nPerBin(nBins, Zero);
    for (const boundBox& cbb : cellBb_)
    {
        for (const label b : binsOf(cbb))
        {
            ++nPerBin[b];
        }
    }

    binCells_.setSize(nPerBin);
    labelList fill(nBins, Zero);
    forAll(cellBb_, celli)
    {
        for (const label b : binsOf(cellBb_[celli]))
        {
            binCells_[b][fill[b]++] = celli;
        }
    }

    // The centres, one bin each (a centre is inside the mesh's box)
    const pointField& cc = mesh_.cellCentres();
    labelList centreBin(mesh_.nCells());
    nPerBin = Zero;
    forAll(cc, celli)
    {
        label b = bin(cc[celli]);
        if (b < 0)
        {
            b = binsOf(boundBox(cc[celli], cc[celli]))[0];
        }
        centreBin[celli] = b;
        ++nPerBin[b];
    }
    centreBinCells_.setSize(nPerBin);
    fill = Zero;
    forAll(centreBin, celli)
    {
        const label b = centreBin[celli];
        centreBinCells_[b][fill[b]++] = celli;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::cellLocator::cellLocator(const polyMesh& mesh)
:
    mesh_(mesh),
    cellBb_(demVof::cellBoxes(mesh)),
    isBox_(mesh.nCells(), false),
    bb_(),
    nBins_(1, 1, 1),
    binSize_(Zero),
    binCells_(),
    centreBinCells_()
{
    const scalarField& V = mesh.cellVolumes();

    forAll(cellBb_, celli)
    {
        const vector span = cellBb_[celli].span();
        const scalar bbVol = span.x()*span.y()*span.z();
        isBox_[celli] = (mag(bbVol - V[celli]) <= 1e-10*bbVol);
    }

    // pointInCell, for cells that are not boxes, uses the tet base points,
    // which OpenFOAM computes on first use with a parallel exchange: if any
    // rank has such a cell, compute them here, on every rank, so that a rank
    // locating particles never waits for ranks that locate none (body-fitted
    // meshes deadlocked).  All-box (Cartesian) meshes never need them.
    if (returnReduce(isBox_.found(false), orOp<bool>()))
    {
        (void)mesh.tetBasePtIs();
    }

    if (mesh.nCells() == 0)
    {
        return;
    }

    bb_ = boundBox(mesh.points(), false);
    sizeBins();
    fillBins();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::demVof::cellLocator::findCell
(
    const point& p,
    const label seed
) const
{
    if (seed >= 0 && seed < mesh_.nCells() && inCell(p, seed))
    {
        return seed;
    }

    const label b = bin(p);
    if (b < 0)
    {
        return -1;
    }

    for (const label celli : binCells_[b])
    {
        if (inCell(p, celli))
        {
            return celli;
        }
    }

    return -1;
}


void Foam::demVof::cellLocator::cellsNear
(
    const point& p,
    const scalar R,
    DynamicList<label>& cells
) const
{
    cells.clear();
    if (mesh_.nCells() == 0)
    {
        return;
    }

    // The bins of the sphere's box, and in each row of bins along x only
    // those the sphere meets
    label lo[3], hi[3];
    for (direction k = 0; k < 3; ++k)
    {
        lo[k] = label(std::floor((p[k] - R - bb_.min()[k])/binSize_[k]));
        hi[k] = label(std::floor((p[k] + R - bb_.min()[k])/binSize_[k]));
        lo[k] = max(label(0), lo[k]);
        hi[k] = min(nBins_[k] - 1, hi[k]);
        if (lo[k] > hi[k])
        {
            return;
        }
    }

    // Distance from p to the interval of bins i along direction k
    auto gap = [&](const direction k, const label i)
    {
        const scalar b0 = bb_.min()[k] + i*binSize_[k];
        return max(max(b0 - p[k], p[k] - b0 - binSize_[k]), scalar(0));
    };

    const pointField& cc = mesh_.cellCentres();
    const scalar R2 = sqr(R);

    for (label k = lo[2]; k <= hi[2]; ++k)
    {
        const scalar dz2 = sqr(gap(2, k));
        for (label j = lo[1]; j <= hi[1]; ++j)
        {
            const scalar rest = R2 - dz2 - sqr(gap(1, j));
            if (rest < 0)
            {
                continue;
            }
            // (padded against round-off at a bin's edge)
            const scalar w = std::sqrt(rest)*(1 + 1e-12) + 1e-12*R;
            const label i0 = max
            (
                lo[0],
                label(std::floor((p[0] - w - bb_.min()[0])/binSize_[0]))
            );
            const label i1 = min
            (
                hi[0],
                label(std::floor((p[0] + w - bb_.min()[0])/binSize_[0]))
            );
            for (label i = i0; i <= i1; ++i)
            {
                for
                (
                    const label celli
                  : centreBinCells_[i + nBins_[0]*(j + nBins_[1]*k)]
                )
                {
                    if (magSqr(cc[celli] - p) < R2)
                    {
                        cells.append(celli);
                    }
                }
            }
        }
    }
}


// ************************************************************************* //
