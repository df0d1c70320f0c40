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

#include "particleMap.H"
#include "coupledPolyPatch.H"
#include "HashSet.H"
#include "clockTime.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::List<Foam::vector> Foam::demVof::particleMap::cyclicShifts() const
{
    // Translation vectors of the cyclic patches (either side, either sign)
    DynamicList<vector> shifts;
    const scalar tol = 1e-9*mag(meshBb_.span());

    auto addShift = [&](const vector& t)
    {
        if (mag(t) < tol)
        {
            return;
        }
        for (const vector& s : shifts)
        {
            if (mag(s - t) < tol || mag(s + t) < tol)
            {
                return;
            }
        }
        shifts.append(t);
    };

    bool rotational = false;
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (isA<coupledPolyPatch>(pp) && pp.size())
        {
            const coupledPolyPatch& cpp = refCast<const coupledPolyPatch>(pp);
            if (!cpp.parallel())
            {
                rotational = true;
            }
            else if (cpp.separated())
            {
                addShift(cpp.separation()[0]);
            }
        }
    }

    // The same set on every rank
    List<List<vector>> allShifts(Pstream::nProcs());
    allShifts[Pstream::myProcNo()] = shifts;
    Pstream::gatherList(allShifts);
    Pstream::scatterList(allShifts);
    shifts.clear();
    for (const List<vector>& l : allShifts)
    {
        for (const vector& t : l)
        {
            addShift(t);
        }
    }
    if (returnReduce(rotational, orOp<bool>()))
    {
        WarningInFunction
            << "Rotational cyclic patches: particles near them are mapped"
            << " on this side only" << endl;
    }

    return shifts;
}


void Foam::demVof::particleMap::findImages()
{
    const List<vector> shifts(cyclicShifts());

    // All combinations of -1, 0, +1 of each shift; the zero shift first
    images_ = List<vector>(1, Zero);
    for (const vector& t : shifts)
    {
        const label n = images_.size();
        for (label i = 0; i < n; ++i)
        {
            images_.append(images_[i] + t);
            images_.append(images_[i] - t);
        }
    }

    if (shifts.size())
    {
        Info<< "DEM: " << shifts.size() << " periodic direction(s), shifts "
            << shifts << endl;
    }
}


bool Foam::demVof::particleMap::meets
(
    const boundBox& bb,
    const point& x,
    const scalar R
)
{
    if (bb.empty())
    {
        return false;
    }
    for (direction k = 0; k < 3; ++k)
    {
        if (x[k] < bb.min()[k] - R || x[k] > bb.max()[k] + R)
        {
            return false;
        }
    }
    return true;
}


Foam::labelListList Foam::demVof::particleMap::destinations
(
    const pointField& x,
    const scalarField& d
) const
{
    const label nProcs = Pstream::nProcs();
    List<DynamicList<label>> send(nProcs);
    labelHashSet ranks;

    forAll(x, i)
    {
        const scalar reach =
            model_.reach(0.5*d[i], DeltaMax_) + SMALL*DeltaMax_;

        ranks.clear();
        for (const vector& shift : images_)
        {
            const point xi(x[i] + shift);
            if (!meets(meshBb_, xi, reach))
            {
                continue;
            }
            forAll(procBb_, proci)
            {
                if (meets(procBb_[proci], xi, reach))
                {
                    ranks.insert(proci);
                }
            }
        }

        for (const label proci : ranks.sortedToc())
        {
            send[proci].append(i);
        }
    }

    labelListList subMap(nProcs);
    forAll(send, proci)
    {
        subMap[proci].transfer(send[proci]);
    }
    return subMap;
}


Foam::labelList Foam::demVof::particleMap::route
(
    const labelList& tag,
    const pointField& x,
    const scalarField& d
)
{
    const label nProcs = Pstream::nProcs();
    labelListList subMap(destinations(x, d));

    labelList recvSizes;
    clockTime exchangeTimer;
    Pstream::exchangeSizes(subMap, recvSizes);
    exchangeTime_ += exchangeTimer.elapsedTime();

    labelListList constructMap(nProcs);
    label n = 0;
    forAll(constructMap, proci)
    {
        constructMap[proci] = identity(recvSizes[proci], n);
        n += recvSizes[proci];
    }
    nRemote_ = n;

    // The particles received in the order of their tags
    labelList rtag(tag);
    exchangeTimer.resetTime();
    mapDistribute(n, labelListList(subMap), labelListList(constructMap))
        .distribute(rtag);
    exchangeTime_ += exchangeTimer.elapsedTime();

    const labelList order(sortByTag(rtag, constructMap));

    map_.reset
    (
        new mapDistribute(n, std::move(subMap), std::move(constructMap))
    );

    return labelList(UIndirectList<label>(rtag, order));
}


Foam::labelList Foam::demVof::particleMap::sortByTag
(
    const labelList& rtag,
    labelListList& constructMap
)
{
    // Not in the order of the LIGGGHTS ranks that sent them: every sum
    // over the particles of a cell is then the same whatever LIGGGHTS'
    // decomposition, which a restart, a balance or another number of ranks
    // changes
    labelList order;
    sortedOrder(rtag, order);
    labelList slot(rtag.size());
    forAll(order, s)
    {
        slot[order[s]] = s;
    }
    for (labelList& slots : constructMap)
    {
        for (label& k : slots)
        {
            k = slot[k];
        }
    }
    return order;
}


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


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::particleMap::particleMap
(
    const fvMesh& mesh,
    const voidFractionModel& model,
    const fileName& dictName
)
:
    mesh_(mesh),
    model_(model),
    dictName_(dictName),
    sizeHint_(),
    locator_(mesh),
    procBb_(Pstream::nProcs()),
    meshBb_(mesh.points(), true),
    DeltaMax_(::cbrt(gMax(mesh.V().field()))),
    images_(1, Zero),
    map_(),
    nLocal_(0),
    nRemote_(0),
    staticReach_(0),
    cellReach_(0),
    sampleApart_(false),
    exchangeTime_(0)
{
    findImages();
    setStatic();

    // Every rank's mesh extent, for routing particles
    procBb_[Pstream::myProcNo()] = locator_.bounds();
    Pstream::gatherList(procBb_);
    Pstream::scatterList(procBb_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demVof::particleMap::mappingDiameters
(
    const scalarField& d,
    const scalarField& spreadScale,
    scalarField& dMap,
    scalarField& dSample
) const
{
    // The solid fraction of the particles as now located, sampled at each
    // particle, less its own share: the others' solid fraction around it
    const scalarField V(constant::mathematical::pi/6.0*pow3(d));
    const scalarField sCells(spread(V));
    const scalarField sAt(average(sCells));

    // Each mapped particle's share, from the diameter located with it
    List<scalar> own(nRemote_);
    const scalarField& Vc = mesh_.V();
    forAll(own, j)
    {
        const labelList& cells = rCells_[j];
        const scalarList& w = rWeights_[j];
        scalar sum = 0;
        forAll(cells, k)
        {
            sum += sqr(w[k])/Vc[cells[k]];
        }
        own[j] = constant::mathematical::pi/6.0*pow3(rD_[j])*sum;
    }
    reverseSum(own);

    // From the packed diameter (neighbours at packedFraction or more) to
    // the loose one (none) linearly; a packed one inside a dense mass
    // (the neighbours' moment 0) over interiorRatio times it, at the
    // mass's edge (the moment edgeMoment or more) over it
    const scalar factor = model_.looseRadiusFactor();
    const scalar sPacked = model_.packedFraction();
    const scalar interior = model_.interiorRatio();

    // The edge is looked for within twice the radius the particle would
    // have inside the mass (within the first pass's cells): over that
    // radius itself the neighbours' centroid is too lumpy, over the loose
    // radius every particle of a mass thinner than it is near an edge
    // (docs/METHOD.md, Parcels)
    tmp<scalarField> tedge;
    if (interior > 1)
    {
        tedge = edgeMoments(d, sCells);
    }

    dMap = d;
    dSample = d;
    forAll(dMap, i)
    {
        const scalar sOthers = max(sAt[i] - own[i], scalar(0));
        const scalar loose = 1 - min(sOthers/sPacked, scalar(1));

        scalar packed = 1;
        if (tedge.valid())
        {
            const scalar edge =
                min(tedge()[i]/model_.edgeMoment(), scalar(1));
            packed = interior - (interior - 1)*edge;
        }

        dMap[i] *= packed + (factor - packed)*loose;
        dSample[i] *= packed + (factor*spreadScale[i] - packed)*loose;
    }
}


Foam::tmp<Foam::scalarField> Foam::demVof::particleMap::edgeMoments
(
    const scalarField& d,
    const scalarField& sCells
) const
{
    // The radius over which the edge is looked for
    const scalar interior = model_.interiorRatio();
    auto edgeRadius = [&](const scalar di)
    {
        return 2*model_.spreadRadius(0.5*interior*di, DeltaMax_);
    };

    const scalarField& Vc = mesh_.V();
    const vectorField& cc = mesh_.cellCentres();

    // Per mapped particle (as located by the last pass): the others'
    // solid weighted by the kernel over R, and its first moment
    List<vector> moment(nRemote_, Zero);
    List<scalar> solid(nRemote_, Zero);
    forAll(moment, j)
    {
        const labelList& cells = rCells_[j];
        const scalarList& w = rWeights_[j];
        const scalar Vj = constant::mathematical::pi/6.0*pow3(rD_[j]);
        const scalar R = edgeRadius(rD_[j]);
        forAll(cells, k)
        {
            const label c = cells[k];

            // The offset to the cell's nearest periodic image
            vector dx(cc[c] - rX_[j]);
            for (const vector& shift : images_)
            {
                const vector t(cc[c] - shift - rX_[j]);
                if (magSqr(t) < magSqr(dx))
                {
                    dx = t;
                }
            }

            const scalar q2 = magSqr(dx)/sqr(R);
            if (q2 < 1)
            {
                // The others' solid fraction: less this particle's share
                const scalar s = sCells[c] - Vj*w[k]/Vc[c];
                const scalar ws = Vc[c]*pow3(1 - q2)*s;
                moment[j] += ws*dx;
                solid[j] += ws;
            }
        }
    }
    reverseSum(moment);
    reverseSum(solid);

    tmp<scalarField> tedge(new scalarField(nLocal_, Zero));
    scalarField& edge = tedge.ref();
    forAll(edge, i)
    {
        edge[i] = mag(moment[i])/(edgeRadius(d[i])*max(solid[i], VSMALL));
    }
    return tedge;
}


void Foam::demVof::particleMap::update
(
    const labelList& tag,
    const pointField& x,
    const scalarField& d,
    const scalarField& spreadScale
)
{
    nLocal_ = tag.size();
    sampleApart_ = false;
    sCells_.clear();
    sWeights_.clear();

    const scalar factor = model_.looseRadiusFactor();
    if (factor <= 1)
    {
        locate(route(tag, x, d), x, d, d);
        return;
    }

    // Routed as far as a loose particle's sample reaches; located with
    // its own loose radius (the neighbours within it seen), then each
    // with its own radius from its neighbours.  A parcel's sample of the
    // fluid is its spread with the loose end scaled by its factor: it is
    // located first and kept apart (docs/METHOD.md, Parcels)
    const scalarField scale
    (
        spreadScale.size() ? spreadScale : scalarField(d.size(), 1.0)
    );
    const bool apart = returnReduce(max(scale) > 1, orOp<bool>());

    const labelList rtag(route(tag, x, factor*scale*d));
    locate(rtag, x, d, factor*d);

    scalarField dMap;
    scalarField dSample;
    mappingDiameters(d, scale, dMap, dSample);
    if (apart)
    {
        locate(rtag, x, d, dSample);
        sCells_.transfer(rCells_);
        sWeights_.transfer(rWeights_);
    }
    locate(rtag, x, d, dMap);
    sampleApart_ = apart;
}


// ************************************************************************* //
