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
    The routing of the particles to the ranks whose part of the mesh their
    reach meets, and back: destinations, route, sortByTag.

\*---------------------------------------------------------------------------*/

#include "particleMap.H"
#include "HashSet.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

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


// ************************************************************************* //
