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
#include "flipOp.H"
#include "clockTime.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Type>
void Foam::demVof::particleMap::reverseSum(List<Type>& remote) const
{
    clockTime timer;
    mapDistributeBase::distribute
    (
        Pstream::commsTypes::nonBlocking,
        List<labelPair>(),
        nLocal_,
        map_().constructMap(),
        false,
        map_().subMap(),
        false,
        remote,
        plusEqOp<Type>(),
        flipOp(),
        Type(Zero)
    );
    exchangeTime_ += timer.elapsedTime();
}


template<class Type>
void Foam::demVof::particleMap::distribute(List<Type>& local) const
{
    clockTime timer;
    map_().distribute(local);
    exchangeTime_ += timer.elapsedTime();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type, class CellValue>
Foam::tmp<Foam::Field<Type>> Foam::demVof::particleMap::averageOf
(
    const CellValue& value
) const
{
    const bool sample = sampleApart_;
    const labelListList& allCells = sample ? sCells_ : rCells_;
    const List<scalarList>& allWeights = sample ? sWeights_ : rWeights_;

    tmp<Field<Type>> tavg(new Field<Type>(nRemote_, Zero));
    Field<Type>& avg = tavg.ref();
    forAll(avg, j)
    {
        const labelList& cells = allCells[j];
        const scalarList& w = allWeights[j];
        forAll(cells, k)
        {
            avg[j] += w[k]*value(cells[k]);
        }
    }
    reverseSum(avg);
    return tavg;
}


template<class Type>
Foam::tmp<Foam::Field<Type>> Foam::demVof::particleMap::spread
(
    const UList<Type>& amounts,
    const bool ofSample
) const
{
    const bool sample = sampleApart_ && ofSample;
    const labelListList& allCells = sample ? sCells_ : rCells_;
    const List<scalarList>& allWeights = sample ? sWeights_ : rWeights_;

    List<Type> remote(amounts);
    distribute(remote);

    tmp<Field<Type>> tcells(new Field<Type>(mesh_.nCells(), Zero));
    Field<Type>& cellValues = tcells.ref();
    const scalarField& Vc = mesh_.V();
    forAll(allCells, j)
    {
        const labelList& cells = allCells[j];
        const scalarList& w = allWeights[j];
        forAll(cells, k)
        {
            cellValues[cells[k]] += remote[j]*w[k]/Vc[cells[k]];
        }
    }
    return tcells;
}


// ************************************************************************* //
