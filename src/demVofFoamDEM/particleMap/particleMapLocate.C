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
    Each particle's cells and weights: the kernel over its images, merged,
    checked against the model's largest diameter, normalised over the
    ranks (weigh, locate, merge, accumulate, checkSizes, normalise).

\*---------------------------------------------------------------------------*/

#include "particleMap.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vector Foam::demVof::particleMap::weigh
(
    const point& x,
    const scalar d,
    const scalar dMap,
    const label centreCell,
    DynamicList<label>& allCells,
    DynamicList<scalar>& allWeights,
    labelPair& nParts,
    vector& staticSums
) const
{
    const scalar r = 0.5*dMap;
    const scalar R = model_.spreadRadius(r, DeltaMax_);
    const scalar reach = model_.reach(r, DeltaMax_);
    const bool split = staticFraction_.size();

    DynamicList<label>& cells = scratchCells_;
    DynamicList<scalar>& weights = scratchWeights_;
    allCells.clear();
    allWeights.clear();
    staticCells_.clear();
    staticWeights_.clear();
    staticSums = Zero;

    forAll(images_, imagei)
    {
        const point xi(x + images_[imagei]);
        if (!meets(locator_.bounds(), xi, reach))
        {
            continue;
        }

        const label seed = (imagei == 0 ? centreCell : -1);
        model_.cellWeights(locator_, xi, R, seed, cells, weights);

        if (split)
        {
            staticSums.y() += removeStatic(cells, weights);
            if (nearStatic(xi, 0.5*d))
            {
                staticSums.x() += addShares(xi, 0.5*d, seed, true);
            }
        }

        if (allCells.empty())
        {
            // One image's cells are distinct (cellsNear): appended, not
            // merged (the merge searches, quadratic in a wide kernel)
            allCells.append(cells);
            allWeights.append(weights);
        }
        else
        {
            merge(allCells, allWeights, cells, weights);
        }
    }

    const scalar spreadSum = sum(allWeights);
    nParts = labelPair(allCells.size(), staticCells_.size());
    allCells.append(staticCells_);
    allWeights.append(staticWeights_);

    // Its centre is in the mesh, or (across a periodic boundary that
    // LIGGGHTS has not yet wrapped it over) one of its images' is
    bool centreIn = (centreCell >= 0);
    for (label imagei = 1; !centreIn && imagei < images_.size(); ++imagei)
    {
        centreIn = (locator_.findCell(x + images_[imagei], -1) >= 0);
    }

    return vector(spreadSum, (centreIn ? 1 : 0), 0);
}


void Foam::demVof::particleMap::locate
(
    const labelList& rtag,
    const pointField& x,
    const scalarField& d,
    const scalarField& dMap
)
{
    // What the ranks that map a particle need of it (the tags came with
    // the routing); its centre and diameter kept for mappingDiameters
    rX_ = x;
    rD_ = d;
    scalarField rdMap(dMap);
    distribute(rX_);
    distribute(rD_);
    distribute(rdMap);
    const pointField& rx = rX_;
    const scalarField& rd = rD_;

    const scalarField& Vc = mesh_.V();
    const scalar maxRatio = model_.maxDiameterRatio();

    rCells_.setSize(nRemote_);
    rWeights_.setSize(nRemote_);
    nParts_.setSize(nRemote_);

    // Per mapped particle: the sum of its raw weights here, and whether its
    // centre is in this rank's mesh; the sums of its split at the static
    // solid
    List<vector> rFound(nRemote_, Zero);
    List<vector> rStatic(nRemote_, Zero);

    Map<label> newLastCell(2*nRemote_ + 1);
    label nTooLarge = 0;
    scalar worstRatio = 0;

    DynamicList<label> cells(64);
    DynamicList<scalar> weights(64);

    forAll(rx, j)
    {
        const auto last = lastCell_.cfind(rtag[j]);
        const label c0 = locator_.findCell(rx[j], last.found() ? *last : -1);

        if (c0 >= 0)
        {
            newLastCell.set(rtag[j], c0);

            const scalar ratio = rd[j]/::cbrt(Vc[c0]);
            if (ratio > maxRatio*(1 + 1e-6))
            {
                ++nTooLarge;
                worstRatio = max(worstRatio, ratio);
            }
        }

        rFound[j] = weigh
        (
            rx[j], rd[j], rdMap[j], c0, cells, weights, nParts_[j],
            rStatic[j]
        );
        rCells_[j] = cells;
        rWeights_[j] = weights;
    }

    lastCell_.transfer(newLastCell);

    // The sphere's shares of the cells without static solid, for the
    // particles at static solid
    if (staticFraction_.size())
    {
        addFreeShares(rx, rd, rStatic);
    }

    checkSizes(nTooLarge, worstRatio);
    normalise(rFound, rStatic);
}


void Foam::demVof::particleMap::merge
(
    DynamicList<label>& allCells,
    DynamicList<scalar>& allWeights,
    const UList<label>& cells,
    const UList<scalar>& weights
) const
{
    if (slot_.size() != mesh_.nCells())
    {
        slot_.setSize(mesh_.nCells(), -1);
    }

    forAll(allCells, k)
    {
        slot_[allCells[k]] = k;
    }
    forAll(cells, k)
    {
        label& s = slot_[cells[k]];
        if (s < 0)
        {
            s = allCells.size();
            allCells.append(cells[k]);
            allWeights.append(weights[k]);
        }
        else
        {
            allWeights[s] += weights[k];
        }
    }
    for (const label c : allCells)
    {
        slot_[c] = -1;
    }
}


void Foam::demVof::particleMap::accumulate
(
    DynamicList<label>& cells,
    DynamicList<scalar>& weights,
    const label c,
    const scalar w
)
{
    const label pos = cells.find(c);
    if (pos < 0)
    {
        cells.append(c);
        weights.append(w);
    }
    else
    {
        weights[pos] += w;
    }
}


void Foam::demVof::particleMap::checkSizes
(
    label nTooLarge,
    scalar worstRatio
) const
{
    const scalar maxRatio = model_.maxDiameterRatio();
    reduce(nTooLarge, sumOp<label>());
    if (nTooLarge)
    {
        reduce(worstRatio, maxOp<scalar>());
        FatalErrorInFunction
            << nTooLarge << " particles are too large for the void fraction"
            << " model '" << model_.type() << "' (diameter up to "
            << worstRatio << " cell lengths; it allows " << maxRatio
            << ")." << nl
            << (
                   model_.type() == "kernel"
                 ? "    Use a coarser mesh or smaller grains"
                 : "    Use 'type kernel;' in the voidFraction dictionary of "
                 + dictName_ + " (up to 4 cell lengths), or a coarser mesh"
               ).c_str()
            << (sizeHint_.size() ? "\n    " + sizeHint_ : string()).c_str()
            << exit(FatalError);
    }
}


void Foam::demVof::particleMap::normalise
(
    const List<vector>& rFound,
    const List<vector>& rStatic
)
{
    // Totals of every particle over the ranks: the spread weights, whether
    // its centre is in a rank's mesh.  A particle whose centre no rank
    // holds is outside the fluid mesh and gets nothing.
    List<vector> found(rFound);
    reverseSum(found);
    List<vector> inStatic(rStatic);
    reverseSum(inStatic);

    found_.setSize(nLocal_);
    forAll(found_, i)
    {
        found_[i] =
        (
            found[i].y() > 0
          ? found[i].x() + inStatic[i].x() + inStatic[i].z()
          : 0
        );
    }

    List<vector> rTotal(found);
    distribute(rTotal);
    distribute(inStatic);

    forAll(rWeights_, j)
    {
        if
        (
            !(rTotal[j].y() > 0)
         || !splitWeights(j, rTotal[j].x(), inStatic[j])
        )
        {
            rCells_[j].clear();
            rWeights_[j].clear();
        }
    }
}


// ************************************************************************* //
