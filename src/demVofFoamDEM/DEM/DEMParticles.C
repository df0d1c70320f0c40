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
    The particles of this rank: read from LIGGGHTS, checked, mapped, given
    their fluid force, removed.

\*---------------------------------------------------------------------------*/

#include "DEM.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demVof::particleCouplings::DEM::readParticles()
{
    dem_->localParticles(tag_, x_, Up_, d_, rhoP_);
    labelList type(dem_->localTypes());

    // LIGGGHTS keeps its atoms in an order of its own, which it changes
    // (sorting them in space now and then, and afresh after a restart).
    // Everything here goes in the order of the tags, so that no sum over
    // particles depends on LIGGGHTS' order and a restarted run repeats the
    // uninterrupted one bit for bit.
    sortedOrder(tag_, lmpIndex_);
    bool identity = true;
    forAll(lmpIndex_, i)
    {
        identity = identity && (lmpIndex_[i] == i);
    }
    if (!identity)
    {
        tag_ = labelList(UIndirectList<label>(tag_, lmpIndex_));
        x_ = pointField(UIndirectList<point>(x_, lmpIndex_));
        Up_ = vectorField(UIndirectList<vector>(Up_, lmpIndex_));
        d_ = scalarField(UIndirectList<scalar>(d_, lmpIndex_));
        rhoP_ = scalarField(UIndirectList<scalar>(rhoP_, lmpIndex_));
        type = labelList(UIndirectList<label>(type, lmpIndex_));
    }

    checkParticles();

    // A parcel's volume is that of its grains; the drag is theirs
    V_ = (constant::mathematical::pi/6.0)*pow3(d_);
    factor_.setSize(type.size());
    forAll(factor_, i)
    {
        factor_[i] = factor(type[i]);
    }
    dGrain_ = d_/factor_;
    nGlobal_ = returnReduce(tag_.size(), sumOp<label>());
    maxTag_ = returnReduce(tag_.size() ? max(tag_) : label(-1), maxOp<label>());
}


void Foam::demVof::particleCouplings::DEM::checkParticles() const
{
    // Non-physical particles are an input error (all ranks agree)
    label nBad = 0;
    forAll(d_, i)
    {
        if (!(d_[i] > 0) || !(rhoP_[i] > 0))
        {
            if (nBad < 5)
            {
                Pout<< "    particle " << tag_[i] << " at " << x_[i]
                    << ": diameter " << d_[i] << ", density " << rhoP_[i]
                    << endl;
            }
            ++nBad;
        }
    }
    reduce(nBad, sumOp<label>());
    if (nBad)
    {
        FatalErrorInFunction
            << nBad << " particles of the DEM input " << input_
            << " have a diameter or density that is not positive"
            << " (the first are listed above)" << exit(FatalError);
    }

    // A DEM state that is no longer finite: stop, keep what was written
    label nInf = 0;
    forAll(x_, i)
    {
        if
        (
            !std::isfinite(x_[i].x()) || !std::isfinite(x_[i].y())
         || !std::isfinite(x_[i].z()) || !std::isfinite(mag(Up_[i]))
        )
        {
            if (nInf < 5)
            {
                Pout<< "    particle " << tag_[i] << ": position " << x_[i]
                    << ", velocity " << Up_[i] << endl;
            }
            ++nInf;
        }
    }
    reduce(nInf, sumOp<label>());
    if (nInf)
    {
        FatalErrorInFunction
            << nInf << " particles have a position or velocity that is not"
            << " finite at t = " << mesh_.time().timeName()
            << " (the first are listed above): the DEM diverged (time steps,"
            << " stiffness?); the last written time is kept as it was"
            << exit(FatalError);
    }
}


void Foam::demVof::particleCouplings::DEM::mapParticles()
{
    // A parcel spreads as a particle of its diameter; a loose one samples
    // the fluid with f times a loose grain's radius ratio: its own wake
    // (f^3 grains' drag in its cells) would else be much of the fluid it
    // samples (docs/METHOD.md, Parcels)
    map_->update(tag_, x_, d_, factor_);

    // Particles that nothing of the mesh holds
    const scalarField& found = map_->found();
    label nLost = 0;
    forAll(found, i)
    {
        if (!(found[i] > 0))
        {
            if (!started_ && nLost < 5)
            {
                Pout<< "    particle " << tag_[i] << " at " << x_[i]
                    << " is outside the fluid mesh" << endl;
            }
            ++nLost;
        }
    }
    nLost_ = returnReduce(nLost, sumOp<label>());

    if (!started_ && nLost_)
    {
        FatalErrorInFunction
            << nLost_ << " of the " << nGlobal_ << " particles of the DEM"
            << " input " << input_ << " are outside the fluid mesh at the"
            << " start (the first are listed above; mesh bounds "
            << boundBox(mesh_.points(), true) << ")" << exit(FatalError);
    }
}


void Foam::demVof::particleCouplings::DEM::pushFluidForce(const vectorField& F)
{
    vectorField Flmp(F.size());
    forAll(lmpIndex_, i)
    {
        Flmp[lmpIndex_[i]] = F[i];
    }
    dem_->setFluidForce(Flmp);
}


void Foam::demVof::particleCouplings::DEM::removeLost()
{
    DynamicList<label> lost;
    const scalarField& found = map_->found();
    forAll(found, i)
    {
        if (!(found[i] > 0))
        {
            lost.append(tag_[i]);
        }
    }

    // The same command on every rank
    List<labelList> allLost(Pstream::nProcs());
    allLost[Pstream::myProcNo()] = lost;
    Pstream::gatherList(allLost);
    Pstream::scatterList(allLost);

    const labelList ids
    (
        ListListOps::combine<labelList>(allLost, accessOp<labelList>())
    );
    const label n = ids.size();
    if (!n)
    {
        return;
    }
    const int64_t step = dem_->step();
    dem_->deleteParticles(ids);

    nRemoved_ += n;
    writeRemoved(step, ids);
    Info<< "DEM: removed " << n << " particles that left the fluid mesh ("
        << nRemoved_ << " so far)" << endl;
}


Foam::scalar Foam::demVof::particleCouplings::DEM::exchangeTime() const
{
    return map_->exchangeTime() - exchangeStart_;
}


void Foam::demVof::particleCouplings::DEM::countVanished
(
    const label nBefore,
    const label maxTagBefore
)
{
    // Grains that LIGGGHTS deleted itself (they left its simulation box):
    // those of the last coupling that are gone, new grains (larger tags,
    // from an insertion) apart
    label nNew = 0;
    for (const label t : tag_)
    {
        if (t > maxTagBefore)
        {
            ++nNew;
        }
    }
    reduce(nNew, sumOp<label>());

    const label n = nBefore - (nGlobal_ - nNew);
    if (n > 0)
    {
        nRemoved_ += n;
        Info<< "DEM: " << n << " particles left LIGGGHTS' simulation box and"
            << " were deleted by LIGGGHTS (" << nRemoved_ << " removed so"
            << " far); make the DEM box enclose the fluid mesh's reach"
            << endl;
    }
}


Foam::demVof::particleCouplings::DEM::grainMomentum
Foam::demVof::particleCouplings::DEM::momentum() const
{
    vector P(Zero);
    scalar M = 0;
    forAll(V_, i)
    {
        const scalar m = rhoP_[i]*V_[i];
        P += m*Up_[i];
        M += m;
    }
    return
    {
        returnReduce(P, sumOp<vector>()),
        returnReduce(M, sumOp<scalar>()),
        nGlobal_
    };
}


// ************************************************************************* //
