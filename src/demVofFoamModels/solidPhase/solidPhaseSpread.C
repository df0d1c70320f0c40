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
    The particle volume a cell cannot hold with eps_p at its floor, spread
    to its face neighbours with room, conserving it exactly.

\*---------------------------------------------------------------------------*/

#include "solidPhase.H"
#include "calculatedFvPatchFields.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::volScalarField Foam::demVof::solidPhase::workField
(
    const word& name
) const
{
    return volScalarField
    (
        IOobject
        (
            "solidPhase:" + name,
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh_,
        dimensionedScalar(dimVolume, Zero),
        calculatedFvPatchScalarField::typeName
    );
}


void Foam::demVof::solidPhase::sumNeighbours
(
    const volScalarField& vf,
    scalarField& sum
) const
{
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();

    sum = 0;
    forAll(own, facei)
    {
        sum[own[facei]] += vf[nei[facei]];
        sum[nei[facei]] += vf[own[facei]];
    }
    forAll(mesh_.boundary(), patchi)
    {
        const fvPatchScalarField& pf = vf.boundaryField()[patchi];
        if (pf.coupled())
        {
            const scalarField pn(pf.patchNeighbourField());
            const labelUList& fc = pf.patch().faceCells();
            forAll(fc, i)
            {
                sum[fc[i]] += pn[i];
            }
        }
    }
}


Foam::tmp<Foam::scalarField> Foam::demVof::solidPhase::transfers
(
    const volScalarField& excess,
    const volScalarField& room,
    const volScalarField& roomAround
) const
{
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const scalarField& around = roomAround.primitiveField();

    // Each cell's excess goes to its neighbours in proportion to their
    // room; both sides of a face compute the same transfer, so the
    // particle volume is conserved exactly
    const auto share = [](scalar ex, scalar r, scalar rAround)
    {
        return rAround > VSMALL ? ex*r/rAround : scalar(0);
    };

    tmp<scalarField> tdV(new scalarField(mesh_.nCells(), Zero));
    scalarField& dV = tdV.ref();
    forAll(own, facei)
    {
        const label o = own[facei];
        const label n = nei[facei];
        const scalar t =
            share(excess[o], room[n], around[o])
          - share(excess[n], room[o], around[n]);
        dV[o] -= t;
        dV[n] += t;
    }
    forAll(mesh_.boundary(), patchi)
    {
        const fvPatchScalarField& ep = excess.boundaryField()[patchi];
        if (ep.coupled())
        {
            const scalarField exN(ep.patchNeighbourField());
            const scalarField roomN
            (
                room.boundaryField()[patchi].patchNeighbourField()
            );
            const scalarField aroundN
            (
                roomAround.boundaryField()[patchi].patchNeighbourField()
            );
            const labelUList& fc = ep.patch().faceCells();
            forAll(fc, i)
            {
                const label c = fc[i];
                dV[c] +=
                    share(exN[i], room[c], aroundN[i])
                  - share(excess[c], roomN[i], around[c]);
            }
        }
    }
    return tdV;
}


Foam::scalar Foam::demVof::solidPhase::spreadExcess(scalarField& sp) const
{
    const scalarField& so = solidFraction_.primitiveField();
    const scalarField& V = mesh_.V();

    // The most particle fraction a cell holds with eps_p at the floor
    const scalarField cap((1 - epsMin_)*(1 - so));

    volScalarField excess(workField("excess"));
    volScalarField room(workField("room"));
    volScalarField roomAround(workField("roomAround"));

    scalar moved = 0;
    for (label sweep = 0; sweep < maxSpreadSweeps_; ++sweep)
    {
        excess.primitiveFieldRef() = max(sp - cap, scalar(0))*V;

        // The weight of a neighbour: its room, and a little more, so that
        // excess also passes on through full cells (a packed bed) towards
        // cells with room
        room.primitiveFieldRef() = (max(cap - sp, scalar(0)) + 1e-3)*V;

        const scalar total = gSum(excess.primitiveField());
        if (total <= SMALL*gSum(V))
        {
            break;
        }
        moved += total;

        excess.correctBoundaryConditions();
        room.correctBoundaryConditions();

        // The room of each cell's face neighbours, across coupled patches
        // too
        sumNeighbours(room, roomAround.primitiveFieldRef());
        roomAround.correctBoundaryConditions();

        sp += transfers(excess, room, roomAround)/V;
    }

    return moved;
}


// ************************************************************************* //
