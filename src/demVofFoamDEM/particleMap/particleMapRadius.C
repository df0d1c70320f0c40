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
    Each particle's mapping radius from its neighbours: packed to loose,
    the edge of a dense mass (mappingDiameters, edgeMoments).

\*---------------------------------------------------------------------------*/

#include "particleMap.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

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


// ************************************************************************* //
