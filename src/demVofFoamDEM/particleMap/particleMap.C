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
