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

#include "DEM.H"
#include "fvMesh.H"
#include "volFields.H"
#include "checkKeywords.H"
#include "clockTime.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "mathematicalConstants.H"
#include "flipOp.H"
#include "coupledPolyPatch.H"
#include "HashSet.H"
#include "addToRunTimeSelectionTable.H"
#include "demVofTime.H"
#include "functionObject.H"
#include "SHA1.H"
#include <fstream>
#include <sstream>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace particleCouplings
{
    defineTypeNameAndDebug(DEM, 0);
    addToRunTimeSelectionTable(particleCoupling, DEM, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Classes * * * * * * * * * * * * * * //

namespace Foam
{
namespace particleCouplings
{

// Writes the particles and LIGGGHTS' restart whenever the fields are
// written (write times, writeNow, a stop signal): registered with the mesh
class DEMstateWriter
:
    public regIOobject
{
    DEM& dem_;

public:

    DEMstateWriter(const fvMesh& mesh, DEM& dem)
    :
        regIOobject
        (
            IOobject
            (
                "DEMstate",
                mesh.time().timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::AUTO_WRITE
            )
        ),
        dem_(dem)
    {}

    virtual bool writeData(Ostream&) const
    {
        return true;
    }

    virtual bool writeObject
    (
        IOstream::streamFormat,
        IOstream::versionNumber,
        IOstream::compressionType,
        const bool
    ) const
    {
        // A failed write stops the run (the time stays incomplete)
        dem_.writeState();
        return true;
    }
};

} // End namespace particleCouplings
} // End namespace Foam


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

// The per-particle values of every rank, in rank order, on the master
// (empty elsewhere); all ranks call
template<class Container>
Container gathered(const Container& local)
{
    using namespace Foam;
    List<Container> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = local;
    Pstream::gatherList(all);
    return
        Pstream::master()
      ? ListListOps::combine<Container>(all, accessOp<Container>())
      : Container();
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Type>
void Foam::particleCouplings::DEM::reverseSum(List<Type>& remote) const
{
    clockTime timer;
    mapDistributeBase::distribute
    (
        Pstream::commsTypes::nonBlocking,
        List<labelPair>(),
        tag_.size(),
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
void Foam::particleCouplings::DEM::distribute(List<Type>& local) const
{
    clockTime timer;
    map_().distribute(local);
    exchangeTime_ += timer.elapsedTime();
}


template<class Type>
Foam::List<Type> Foam::particleCouplings::DEM::cellAverage
(
    const GeometricField<Type, fvPatchField, volMesh>& fld
) const
{
    List<Type> avg(nRemote_, Zero);
    forAll(avg, j)
    {
        const labelList& cells = rCells_[j];
        const scalarList& w = rWeights_[j];
        forAll(cells, k)
        {
            avg[j] += w[k]*fld[cells[k]];
        }
    }
    return avg;
}


void Foam::particleCouplings::DEM::checkSetup() const
{
    const fileName where(input_);

    if (dem_->units() != "si")
    {
        FatalErrorInFunction
            << "The DEM input " << where << " uses units '"
            << dem_->units() << "'; demVofFoam needs 'units si'"
            << exit(FatalError);
    }
    if (!dem_->hasCoupling() || !dem_->hasFluidForce())
    {
        FatalErrorInFunction
            << "The DEM input " << where << " must define"
            << " 'fix ID all couple/cfd couple_every 0 mpi' and"
            << " 'fix ID2 all couple/cfd/force' (found couple/cfd: "
            << dem_->hasCoupling() << ", couple/cfd/force: "
            << dem_->hasFluidForce() << ")" << exit(FatalError);
    }
    if (!(dem_->timeStep() > 0))
    {
        FatalErrorInFunction
            << "The DEM input " << where << " sets no positive timestep"
            << exit(FatalError);
    }

    const Time& runTime = mesh_.time();
    const scalar dtDEM = dem_->timeStep();
    const bool adjust =
        runTime.controlDict().lookupOrDefault("adjustTimeStep", false);

    const scalar maxDeltaT =
        runTime.controlDict().lookupOrDefault<scalar>("maxDeltaT", GREAT);
    if (adjust && maxDeltaT < dtDEM*(1 - 1e-9))
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "maxDeltaT = " << maxDeltaT << " in "
            << runTime.controlDict().name() << " is less than the DEM time"
            << " step " << dtDEM << " (timestep in " << where << "): a"
            << " CFD step holds a whole number >= 1 of DEM steps." << nl
            << "    Set maxDeltaT >= " << dtDEM << " or reduce the DEM"
            << " timestep" << exit(FatalIOError);
    }

    const scalar span = runTime.endTime().value() - runTime.value();
    if (span > 0 && span < 0.5*dtDEM)
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "endTime = " << runTime.endTime().value() << " in "
            << runTime.controlDict().name() << " is less than half a DEM"
            << " time step (" << dtDEM << " s, " << where << ") after the"
            << " start time " << runTime.timeName() << ": nothing would be"
            << " computed" << exit(FatalIOError);
    }

    if (!adjust)
    {
        const scalar n = runTime.deltaTValue()/dtDEM;
        if (n < 1 - 1e-9 || mag(n - std::round(n)) > 1e-6*n)
        {
            FatalIOErrorInFunction(runTime.controlDict())
                << "deltaT = " << runTime.deltaTValue() << " in "
                << runTime.controlDict().name() << " is not a whole"
                << " multiple of the DEM time step " << dtDEM << " (from "
                << where << ")." << nl
                << "    Set deltaT to n x " << dtDEM << ", or"
                << " 'adjustTimeStep yes' to let demVofFoam choose n"
                << exit(FatalIOError);
        }
    }
}


bool Foam::particleCouplings::DEM::meets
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


void Foam::particleCouplings::DEM::findImages()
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
    rotational = returnReduce(rotational, orOp<bool>());

    if (rotational)
    {
        WarningInFunction
            << "Rotational cyclic patches: particles near them are mapped"
            << " on this side only" << endl;
    }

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


void Foam::particleCouplings::DEM::readParticles()
{
    dem_->localParticles(tag_, x_, Up_, d_, rhoP_);

    // LIGGGHTS keeps its atoms in an order of its own, which it changes
    // (sorting them in space now and then, and afresh after a restart).
    // Everything here goes in the order of the tags, so that no sum over
    // particles depends on LIGGGHTS' order and a restarted run repeats the
    // uninterrupted one bit for bit.
    sortedOrder(tag_, lmpIndex_);
    {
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
        }
    }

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

    V_ = (constant::mathematical::pi/6.0)*pow3(d_);
    nGlobal_ = returnReduce(tag_.size(), sumOp<label>());
    maxTag_ = returnReduce(tag_.size() ? max(tag_) : label(-1), maxOp<label>());
}


void Foam::particleCouplings::DEM::route()
{
    const label nProcs = Pstream::nProcs();

    List<DynamicList<label>> send(nProcs);

    labelHashSet destinations;

    forAll(x_, i)
    {
        const scalar reach =
            voidFraction_->reach(0.5*d_[i], DeltaMax_) + SMALL*DeltaMax_;

        destinations.clear();
        for (const vector& shift : images_)
        {
            const point xi(x_[i] + shift);
            if (!meets(meshBb_, xi, reach))
            {
                continue;
            }
            forAll(procBb_, proci)
            {
                if (meets(procBb_[proci], xi, reach))
                {
                    destinations.insert(proci);
                }
            }
        }

        for (const label proci : destinations.sortedToc())
        {
            send[proci].append(i);
        }
    }

    labelListList subMap(nProcs);
    forAll(send, proci)
    {
        subMap[proci].transfer(send[proci]);
    }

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

    map_.reset
    (
        new mapDistribute(n, std::move(subMap), std::move(constructMap))
    );
}


void Foam::particleCouplings::DEM::locate()
{
    // What the ranks that map a particle need of it
    pointField rx(x_);
    scalarField rd(d_);
    labelList rtag(tag_);
    rUp_ = Up_;
    distribute(rx);
    distribute(rd);
    distribute(rtag);
    distribute(rUp_);
    rV_ = (constant::mathematical::pi/6.0)*pow3(rd);

    const scalarField& Vc = mesh_.V();
    const scalar maxRatio = voidFraction_->maxDiameterRatio();

    rCells_.setSize(nRemote_);
    rWeights_.setSize(nRemote_);

    // Per mapped particle: the sum of its raw weights here, and whether its
    // centre is in this rank's mesh
    List<vector> rFound(nRemote_, Zero);

    Map<label> newLastCell(2*nRemote_ + 1);
    label nTooLarge = 0;
    scalar worstRatio = 0;

    DynamicList<label> cells(64);
    DynamicList<scalar> weights(64);
    DynamicList<label> imageCells(64);
    DynamicList<scalar> imageWeights(64);

    forAll(rx, j)
    {
        const scalar r = 0.5*rd[j];
        const scalar R = voidFraction_->spreadRadius(r, DeltaMax_);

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

        // The particle and its periodic images that reach this mesh
        DynamicList<label>& allCells = imageCells;
        DynamicList<scalar>& allWeights = imageWeights;
        allCells.clear();
        allWeights.clear();

        const scalar reach = voidFraction_->reach(r, DeltaMax_);
        forAll(images_, imagei)
        {
            const point xi(rx[j] + images_[imagei]);
            if (!meets(locator_.bounds(), xi, reach))
            {
                continue;
            }

            voidFraction_->cellWeights
            (
                locator_, xi, R, (imagei == 0 ? c0 : -1), cells, weights
            );

            forAll(cells, k)
            {
                const label pos = allCells.find(cells[k]);
                if (pos < 0)
                {
                    allCells.append(cells[k]);
                    allWeights.append(weights[k]);
                }
                else
                {
                    allWeights[pos] += weights[k];
                }
            }
        }

        // Its centre is in the mesh, or (across a periodic boundary that
        // LIGGGHTS has not yet wrapped it over) one of its images' is
        bool centreIn = (c0 >= 0);
        for (label imagei = 1; !centreIn && imagei < images_.size(); ++imagei)
        {
            centreIn = (locator_.findCell(rx[j] + images_[imagei], -1) >= 0);
        }

        rCells_[j] = allCells;
        rWeights_[j] = allWeights;
        rFound[j] = vector(sum(allWeights), (centreIn ? 1 : 0), 0);
    }

    lastCell_.transfer(newLastCell);

    reduce(nTooLarge, sumOp<label>());
    if (nTooLarge)
    {
        reduce(worstRatio, maxOp<scalar>());
        FatalErrorInFunction
            << nTooLarge << " particles are too large for the void fraction"
            << " model '" << voidFraction_->type() << "' (diameter up to "
            << worstRatio << " cell lengths; it allows " << maxRatio
            << ")." << nl
            << (
                   voidFraction_->type() == "kernel"
                 ? "    Use a coarser mesh or smaller grains"
                 : "    Use 'type kernel;' in the voidFraction dictionary of "
                 + couplingDict_.name() + " (up to 4 cell lengths), or a"
                   " coarser mesh"
               ).c_str() << exit(FatalError);
    }

    // Totals of every particle over the ranks; its weights renormalised.
    // A particle whose centre no rank holds is outside the fluid mesh and
    // gets nothing.
    List<vector> found(rFound);
    reverseSum(found);

    found_.setSize(tag_.size());
    forAll(found_, i)
    {
        found_[i] = (found[i].y() > 0 ? found[i].x() : 0);
    }

    scalarField rTotal(found_);
    distribute(rTotal);

    forAll(rWeights_, j)
    {
        scalarList& w = rWeights_[j];
        if (rTotal[j] > 0)
        {
            for (scalar& wk : w)
            {
                wk /= rTotal[j];
            }
        }
        else
        {
            rCells_[j].clear();
            w.clear();
        }
    }

    // Particles that nothing of the mesh holds
    label nLost = 0;
    forAll(found_, i)
    {
        if (!(found_[i] > 0))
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


void Foam::particleCouplings::DEM::removeLost()
{
    DynamicList<label> lost;
    forAll(found_, i)
    {
        if (!(found_[i] > 0))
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


Foam::autoPtr<Foam::OFstream> Foam::particleCouplings::DEM::openData
(
    const word& name,
    const string& header
) const
{
    // postProcessing/DEM/<start time>/, as a function object's output
    const Time& runTime = mesh_.time();
    const fileName dir
    (
        runTime.globalPath()/functionObject::outputPrefix/"DEM"
       /runTime.timeName(runTime.startTime().value())
    );
    mkDir(dir);
    autoPtr<OFstream> os(new OFstream(dir/name));
    os->precision(12);
    *os << header.c_str() << endl;
    return os;
}


void Foam::particleCouplings::DEM::checkData(const OFstream& os)
{
    if (!os.good())
    {
        FatalErrorInFunction
            << "Could not write " << os.name() << " (a full disk, a quota?)"
            << exit(FatalError);
    }
}


void Foam::particleCouplings::DEM::writeRemoved
(
    const int64_t step,
    const labelList& tags
)
{
    if (!Pstream::master())
    {
        return;
    }
    if (!removedFile_.valid())
    {
        removedFile_ = openData
        (
            "removedParticles.dat",
            "# Grains removed after they left the fluid mesh\n"
            "# Time\tDEM step\tcount\ttags"
        );
    }

    OFstream& os = *removedFile_;
    os  << mesh_.time().timeName() << tab << step << tab << tags.size()
        << tab;
    forAll(tags, i)
    {
        os  << (i ? " " : "") << tags[i];
    }
    os  << endl;
    checkData(os);
}


Foam::particleCouplings::DEM::grainMomentum
Foam::particleCouplings::DEM::momentum() const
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


void Foam::particleCouplings::DEM::writeBudget()
{
    // What LIGGGHTS did over the run against what it was given: the
    // grains' change of momentum (their velocities before and after)
    // less the impulse of the fluid force held over the run (the force is
    // constant over it: the wrapper corrects the last step's force when
    // it hands a new one over) and of gravity (constant/g).  The rest is
    // what walls did (grain-grain contacts cancel).
    const grainMomentum after(momentum());
    const grainMomentum& before = lastRun_.before;
    const vector dP(after.P - before.P);
    const vector Ifluid(lastRun_.T*lastRun_.Ffluid);
    const vector Igravity(lastRun_.T*before.M*lastRun_.g);
    const vector rest(dP - Ifluid - Igravity);

    if (!Pstream::master())
    {
        return;
    }
    if (!budgetFile_.valid())
    {
        budgetFile_ = openData
        (
            "momentum.dat",
            "# Momentum of the grains over each DEM run [N s]: change dP,"
            " impulse of the fluid force and of gravity, the rest (walls;"
            " 0 without wall contacts)\n"
            "# Time\tgrains before\tafter\tP\tdP\tI_fluid\tI_gravity"
            "\trest"
        );
    }
    OFstream& os = *budgetFile_;
    os  << mesh_.time().timeName() << tab << before.n << tab << after.n
        << tab << after.P << tab << dP << tab << Ifluid << tab << Igravity
        << tab << rest << endl;
    checkData(os);
}


void Foam::particleCouplings::DEM::pushFluidForce(const vectorField& F)
{
    vectorField Flmp(F.size());
    forAll(lmpIndex_, i)
    {
        Flmp[lmpIndex_[i]] = F[i];
    }
    dem_->setFluidForce(Flmp);
}


void Foam::particleCouplings::DEM::writeState()
{
    if (!atCoupling())
    {
        WarningInFunction
            << "Time " << mesh_.time().timeName() << " is written between"
            << " two couplings (a write not planned at the start of the"
            << " step): the grains written are those of the last coupling,"
            << " " << stepsSinceCoupling_ << " CFD step(s) earlier; a"
            << " restart from it is not the continuous run" << endl;
    }
    writeParticles();
    writeRestart();
}


Foam::fileName Foam::particleCouplings::DEM::caseRoot() const
{
    // A serial case directory may be named processor..., which OpenFOAM
    // would take for a part of a parallel case
    const Time& runTime = mesh_.time();
    return Pstream::parRun() ? runTime.globalPath() : runTime.path();
}


Foam::word Foam::particleCouplings::DEM::fileDigest(const fileName& file)
{
    std::ifstream is(file.c_str(), std::ios::binary);
    SHA1 sha;
    std::vector<char> buf(1 << 16);
    while (is.good())
    {
        is.read(buf.data(), buf.size());
        sha.append(buf.data(), is.gcount());
    }
    return word(sha.digest().str());
}


Foam::word Foam::particleCouplings::DEM::grainsDigest() const
{
    // LIGGGHTS' grains as it holds them now (all ranks), in tag order:
    // tags, positions and velocities, bit for bit
    labelList localTag;
    pointField localX;
    vectorField localU;
    scalarField d;
    scalarField rho;
    dem_->localParticles(localTag, localX, localU, d, rho);

    const labelList tag(gathered(localTag));
    const pointField x(gathered(localX));
    const vectorField U(gathered(localU));

    word digest;
    if (Pstream::master())
    {
        labelList order;
        sortedOrder(tag, order);
        SHA1 sha;
        for (const label i : order)
        {
            sha.append(reinterpret_cast<const char*>(&tag[i]), sizeof(label));
            sha.append(reinterpret_cast<const char*>(x[i].cdata()), 3*8);
            sha.append(reinterpret_cast<const char*>(U[i].cdata()), 3*8);
        }
        digest = sha.digest().str();
    }
    Pstream::scatter(digest);
    return digest;
}


void Foam::particleCouplings::DEM::writeRestart()
{
    // In the time directory's uniform/ (of the master in parallel), so
    // that purgeWrite removes it with the fields and reconstructPar and
    // decomposePar carry it with the time
    const Time& runTime = mesh_.time();
    const fileName dir(runTime.timePath()/"uniform"/"DEM");
    fileName file(dir/"liggghts.restart");
    if (Pstream::master())
    {
        mkDir(dir);
        if (exists(file, false, false))
        {
            rm(file);
        }
    }
    Pstream::scatter(file);

    if (!dem_->writeRestart(file))
    {
        FatalErrorInFunction
            << "LIGGGHTS could not write its restart " << file
            << " completely (a full disk, a quota?)." << nl
            << "    Time " << runTime.timeName() << " is left incomplete;"
            << " the last complete time is as it was" << exit(FatalError);
    }

    record_.clear();
    record_.add("type", word("DEM"));
    record_.add("restart", fileName("uniform/DEM/liggghts.restart"));
    if (Pstream::master())
    {
        record_.add("bytes", string(std::to_string(Foam::fileSize(file))));
        record_.add("sha1", string(fileDigest(file)));
    }
    record_.add("nParticles", dem_->nGlobal());
    record_.add("step", string(std::to_string(dem_->step())));
    record_.add("grains", string(grainsDigest()));
    if (rampLeft_ > 0)
    {
        // The fluid's solid fraction is still on its way to the grains'
        // (couplings every N > 1 steps): the time it has left
        std::ostringstream os;
        os.precision(17);
        os << rampLeft_;
        record_.add("rampLeft", string(os.str()));
    }
    Pstream::scatter(record_);
}


Foam::dictionary Foam::particleCouplings::DEM::writeRecord() const
{
    return record_;
}


void Foam::particleCouplings::DEM::writeParticles() const
{
    const labelList tag(gathered(tag_));
    const pointField x(gathered(x_));
    const vectorField U(gathered(Up_));
    const scalarField d(gathered(d_));
    const scalarField rho(gathered(rhoP_));
    const vectorField F(gathered(F_));

    if (!Pstream::master())
    {
        return;
    }

    const Time& runTime = mesh_.time();
    const fileName dir(caseRoot()/"VTK"/"particles");
    const word file("particles_" + runTime.timeName() + ".vtk");
    if (!mkDir(dir) || !isDir(dir))
    {
        FatalErrorInFunction
            << "Cannot create the directory " << dir << " for the grains"
            << " (is it a file, or the case not writable?)." << nl
            << "    Time " << runTime.timeName() << " is left incomplete;"
            << " the last complete time is as it was" << exit(FatalError);
    }

    {
        OFstream os(dir/file);
        os.precision(10);
        os  << "# vtk DataFile Version 3.0" << nl
            << "demVofFoam particles at t = " << runTime.timeName() << nl
            << "ASCII" << nl
            << "DATASET POLYDATA" << nl
            << "POINTS " << x.size() << " double" << nl;
        for (const point& p : x)
        {
            os  << p.x() << ' ' << p.y() << ' ' << p.z() << nl;
        }
        os  << "VERTICES " << x.size() << ' ' << 2*x.size() << nl;
        forAll(x, i)
        {
            os  << "1 " << i << nl;
        }
        os  << "POINT_DATA " << x.size() << nl
            << "SCALARS id int 1" << nl << "LOOKUP_TABLE default" << nl;
        for (const label t : tag)
        {
            os  << t << nl;
        }
        os  << "SCALARS diameter double 1" << nl
            << "LOOKUP_TABLE default" << nl;
        for (const scalar v : d)
        {
            os  << v << nl;
        }
        os  << "SCALARS radius double 1" << nl
            << "LOOKUP_TABLE default" << nl;
        for (const scalar v : d)
        {
            os  << 0.5*v << nl;
        }
        os  << "SCALARS density double 1" << nl
            << "LOOKUP_TABLE default" << nl;
        for (const scalar v : rho)
        {
            os  << v << nl;
        }
        os  << "VECTORS velocity double" << nl;
        for (const vector& v : U)
        {
            os  << v.x() << ' ' << v.y() << ' ' << v.z() << nl;
        }
        os  << "VECTORS fluidForce double" << nl;
        for (const vector& v : F)
        {
            os  << v.x() << ' ' << v.y() << ' ' << v.z() << nl;
        }
        os.flush();
        if (!os.good())
        {
            FatalErrorInFunction
                << "Cannot write the grains to " << dir/file
                << " (a full disk, or not writable?)." << nl
                << "    Time " << runTime.timeName() << " is left"
                << " incomplete; the last complete time is as it was"
                << exit(FatalError);
        }
    }

    // ParaView's time series of every particle file written so far
    DynamicList<scalar> times;
    DynamicList<word> files;
    for (const fileName& f : readDir(dir, fileName::FILE))
    {
        const word name(f.name());
        if (name.size() > 14 && name.startsWith("particles_"))
        {
            const word t(name.substr(10, name.size() - 14));
            scalar value;
            if (readScalar(t, value))
            {
                times.append(value);
                files.append(name);
            }
        }
    }
    labelList order;
    sortedOrder(times, order);

    const fileName seriesFile(caseRoot()/"VTK"/"particles.vtk.series");
    OFstream series(seriesFile + ".tmp");
    series
        << "{" << nl << "  \"file-series-version\" : \"1.0\"," << nl
        << "  \"files\" : [" << nl;
    forAll(order, k)
    {
        series
            << "    { \"name\" : \"particles/" << files[order[k]]
            << "\", \"time\" : " << times[order[k]] << " }"
            << (k + 1 < order.size() ? "," : "") << nl;
    }
    series << "  ]" << nl << "}" << nl;
    series.flush();
    if (!series.good() || !mv(seriesFile + ".tmp", seriesFile))
    {
        FatalErrorInFunction
            << "Cannot write " << seriesFile << " (a full disk, or not"
            << " writable?)" << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleCouplings::DEM::DEM
(
    const fvMesh& mesh,
    const dictionary& couplingDict
)
:
    particleCoupling(mesh, couplingDict),
    input_(),
    couplingInterval_(1),
    logFile_(),
    dem_(),
    voidFraction_(),
    drag_(),
    forces_(),
    locator_(mesh),
    procBb_(Pstream::nProcs()),
    DeltaMax_(::cbrt(gMax(mesh.V().field()))),
    images_(1, Zero),
    meshBb_(mesh.points(), true),
    timeOffset_(0),
    timeSinceCoupling_(0),
    stepsSinceCoupling_(0),
    coupleNext_(true),
    endNext_(false),
    endThis_(false),
    fractionTarget_(),
    rampLeft_(0),
    lastRun_{{Zero, 0, 0}, Zero, 0, Zero},
    started_(false),
    restarted_(false),
    impulseTime_(0),
    reactionApplied_(Zero),
    nRemote_(0),
    nGlobal_(0),
    nLost_(0),
    nRemoved_(0),
    timeDEM_(0),
    timeMap_(0),
    timeForces_(0),
    timeFluid_(0),
    exchangeTime_(0),
    fluidTimer_(),
    writer_(),
    record_(),
    maxTag_(-1)
{
    if (!couplingDict.isDict("DEM"))
    {
        FatalIOErrorInFunction(couplingDict)
            << "'particles DEM;' needs a dictionary DEM { input"
            << " \"DEM/in.liggghts\"; } in " << couplingDict.name()
            << exit(FatalIOError);
    }
    const dictionary& dict = couplingDict.subDict("DEM");

    demVof::checkKeywords
    (
        dict,
        wordList({"input", "couplingInterval", "log"})
    );

    if (!dict.found("input"))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'input' (the LIGGGHTS input script, e.g."
            << " \"DEM/in.liggghts\") is missing from " << dict.name()
            << exit(FatalIOError);
    }

    input_ = dict.get<fileName>("input").expand();
    logFile_ =
        dict.lookupOrDefault<fileName>("log", "DEM/log.liggghts").expand();

    couplingInterval_ = dict.lookupOrDefault<label>("couplingInterval", 1);
    if (couplingInterval_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "couplingInterval in " << dict.name() << " is "
            << couplingInterval_ << "; it must be a whole number >= 1"
            << exit(FatalIOError);
    }

    const fileName inputPath
    (
        input_.isAbsolute() ? input_ : caseRoot()/input_
    );
    if (!isFile(inputPath))
    {
        FatalIOErrorInFunction(dict)
            << "DEM input '" << input_.c_str() << "' (keyword 'input' in "
            << dict.name() << ") not found: " << inputPath
            << exit(FatalIOError);
    }

    // Models
    voidFraction_ = voidFractionModel::New
    (
        demVof::modelDict(couplingDict, "voidFraction")
    );
    drag_ = dragModel::New(demVof::modelDict(couplingDict, "drag"));

    const dictionary forcesDict(demVof::modelDict(couplingDict, "forces"));
    bool hasPressureGradient = false;
    for (const entry& e : forcesDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(forcesDict)
                << "Entry '" << e.keyword() << "' of " << forcesDict.name()
                << " must be a dictionary, e.g. addedMass { Cam 0.5; }"
                << exit(FatalIOError);
        }
        forces_.append(particleForce::New(e.keyword(), e.dict()));
        hasPressureGradient =
            hasPressureGradient || e.keyword() == "pressureGradient";
    }
    if (!hasPressureGradient)
    {
        forces_.append
        (
            particleForce::New("pressureGradient", dictionary::null)
        );
    }

    findImages();

    // Every rank's mesh extent, for routing particles
    procBb_[Pstream::myProcNo()] = locator_.bounds();
    Pstream::gatherList(procBb_);
    Pstream::scatterList(procBb_);

    // LIGGGHTS, with the case's DEM input; from a written time, its
    // LIGGGHTS restart (checked against the time's completion record) is
    // the index variable "restart" of the input
    const fileName restart(findRestart());
    List<Pair<string>> variables;
    if (!restart.empty())
    {
        Info<< "DEM: restarting LIGGGHTS from " << restart << endl;
        variables.append(Pair<string>("restart", restart));
        restarted_ = true;
    }
    dem_.reset(new liggghtsWrapper(caseRoot()/logFile_, variables));
    dem_->runFile(inputPath);

    const label every = dem_->quietCoupling();
    if (every)
    {
        Info<< "DEM: fix couple/cfd couple_every " << every << " in "
            << input_ << " would print a line every " << every << " DEM"
            << " step(s); set to 0 (demVofFoam drives the coupling; write"
            << " couple_every 0)" << endl;
    }

    if (restarted_)
    {
        checkRestarted(restart);
        if (record_.found("rampLeft"))
        {
            rampLeft_ = std::stod(record_.get<string>("rampLeft"));
        }
    }

    checkSetup();

    timeOffset_ = dem_->time() - mesh.time().value();

    writer_.reset(new DEMstateWriter(mesh, *this));

    Info<< "DEM: LIGGGHTS " << input_ << ", " << dem_->nGlobal()
        << " particles, DEM time step " << dem_->timeStep()
        << " s, coupling every " << couplingInterval_ << " CFD step(s),"
        << " log " << logFile_ << endl;
}


Foam::fileName Foam::particleCouplings::DEM::findRestart()
{
    const Time& runTime = mesh_.time();
    const fileName timeDir(runTime.timePath());

    if (!demVof::demVofTime::written(timeDir))
    {
        // An initial state: LIGGGHTS starts from its input as it is
        return fileName::null;
    }

    const fileName recordFile
    (
        timeDir/"uniform"/demVof::demVofTime::recordName
    );
    const dictionary record(demVof::demVofTime::readRecord(timeDir));
    if (record.empty())
    {
        FatalErrorInFunction
            << "The start time " << runTime.timeName() << " has no"
            << " completion record " << recordFile << ": there is no"
            << " record of the grains written with it, so they cannot be"
            << " continued. Start from a complete time written by"
            << " demVofFoam" << exit(FatalError);
    }
    if (!record.isDict("particles"))
    {
        Info<< "DEM: the start time " << runTime.timeName() << " was"
            << " written without grains; LIGGGHTS starts from its input"
            << endl;
        return fileName::null;
    }
    const dictionary& rec = record.subDict("particles");

    // The restart file, as written (the master reads it)
    const fileName file(timeDir/rec.get<fileName>("restart"));
    if (Pstream::master())
    {
        string problem;
        if (!isFile(file))
        {
            problem = "it is missing";
        }
        else if
        (
            std::to_string(Foam::fileSize(file)) != rec.get<string>("bytes")
        )
        {
            problem =
                "it has " + std::to_string(Foam::fileSize(file))
              + " bytes, " + rec.get<string>("bytes") + " were written";
        }
        else if (fileDigest(file) != rec.get<string>("sha1"))
        {
            problem = "its contents differ from what was written";
        }
        if (!problem.empty())
        {
            FatalErrorInFunction
                << "LIGGGHTS' restart " << file << " of the start time "
                << runTime.timeName() << " is damaged: " << problem.c_str()
                << " (completion record " << recordFile << ")." << nl
                << "    The grains cannot be continued from it; start from"
                << " another complete time" << exit(FatalError);
        }
    }
    record_ = rec;
    return file;
}


void Foam::particleCouplings::DEM::checkRestarted
(
    const fileName& restart
) const
{
    // The DEM input must have read ${restart} and left the grains as
    // they were written
    const string step(std::to_string(dem_->step()));
    const label n = dem_->nGlobal();
    const word grains(grainsDigest());

    if
    (
        step != record_.get<string>("step")
     || n != record_.get<label>("nParticles")
     || grains != record_.get<string>("grains")
    )
    {
        FatalErrorInFunction
            << "After the DEM input " << input_ << " LIGGGHTS holds " << n
            << " grains at DEM step " << step.c_str() << "; the restart "
            << restart << " holds " << record_.get<label>("nParticles")
            << " at step " << record_.get<string>("step").c_str()
            << (
                   grains == record_.get<string>("grains")
                 ? "" : ", and the grains differ"
               ) << "." << nl
            << "    The input must continue from it: 'read_restart"
            << " ${restart}' (with 'variable restart index <first-run"
            << " file>' for the first run), and change no grain before the"
            << " first run" << exit(FatalError);
    }
}


void Foam::particleCouplings::DEM::checkResponseTime() const
{
    // The fluid force on a grain is computed from its velocity at the
    // coupling and held over the coupling interval T: explicit in the
    // grain's velocity, stable only while T < 2 tau_p, tau_p = rho_p/K
    const scalar T = couplingInterval_*mesh_.time().deltaTValue();
    scalar worst = 0;
    label worstTag = -1;
    forAll(K_, i)
    {
        const scalar ratio = T*K_[i]/rhoP_[i];
        if (ratio > worst)
        {
            worst = ratio;
            worstTag = tag_[i];
        }
    }
    const scalar globalWorst = returnReduce(worst, maxOp<scalar>());
    if (globalWorst >= 2)
    {
        if (worst < globalWorst)
        {
            worstTag = -1;
        }
        reduce(worstTag, maxOp<label>());
        FatalErrorInFunction
            << "At t = " << mesh_.time().timeName() << " the fluid force on"
            << " grain " << worstTag << " is held over " << T << " s ("
            << couplingInterval_ << " CFD step(s)), " << globalWorst
            << " times its response time rho_p/K: the explicit exchange"
            << " is unstable beyond 2 tau_p." << nl
            << "    Reduce couplingInterval in " << couplingDict_.name()
            << " or the time step (maxDeltaT, deltaT); the last written time"
            << " is kept as it was" << exit(FatalError);
    }
}


void Foam::particleCouplings::DEM::countVanished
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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::particleCouplings::DEM::constrainDeltaT
(
    const scalar deltaT
) const
{
    const Time& runTime = mesh_.time();
    const scalar dtDEM = dem_->timeStep();

    // During the run, a step the Courant numbers (or maxDeltaT) allow
    // must hold one DEM step at least
    if
    (
        runTime.timeIndex() > runTime.startTimeIndex()
     && deltaT < dtDEM*(1 - 1e-9)
    )
    {
        FatalErrorInFunction
            << "At t = " << runTime.timeName() << " the Courant numbers"
            << " (maxCo, maxAlphaCo in " << runTime.controlDict().name()
            << ") allow a time step of " << deltaT << " s, less than the"
            << " DEM time step " << dtDEM << " s (timestep in " << input_
            << ")." << nl
            << "    Reduce the DEM timestep; the last written time is kept"
            << " as it was" << exit(FatalError);
    }

    scalar n = max(scalar(1), std::floor(deltaT/dtDEM*(1 + 1e-9)));

    // End on endTime (to the nearest DEM step): the last step takes what
    // is left, the one before half of what is left for two steps (else
    // OpenFOAM stops short, less than half a step before endTime)
    const scalar left =
        std::round((runTime.endTime().value() - runTime.value())/dtDEM);
    if (left >= 1 && left <= n)
    {
        n = left;
    }
    else if (left > n && left < 2*n)
    {
        n = std::ceil(0.5*left);
    }
    return n*dtDEM;
}


void Foam::particleCouplings::DEM::advanceDEM()
{
    // The fluid force of the interval (its mean over the interval) was
    // handed over at its last step
    const scalar dtDEM = dem_->timeStep();
    const scalar n = timeSinceCoupling_/dtDEM;
    const label nSteps = label(std::round(n));

    if (nSteps < 1 || mag(n - nSteps) > 1e-6*n)
    {
        FatalErrorInFunction
            << "The CFD time since the last coupling, "
            << timeSinceCoupling_ << " s, is not a whole number of DEM"
            << " steps of " << dtDEM << " s (" << n << ")." << nl
            << "    With DEM the time step must stay a multiple of the"
            << " DEM time step: use 'adjustTimeStep yes' (demVofFoam"
            << " then chooses it), or a fixed deltaT = n x " << dtDEM
            << exit(FatalError);
    }

    // For the momentum budget: the grains before, the force LIGGGHTS
    // holds, the run's length
    lastRun_.before = momentum();
    lastRun_.Ffluid = returnReduce(dem_->fluidForceSum(), sumOp<vector>());
    lastRun_.T = timeSinceCoupling_;

    dem_->advance(nSteps);

    const scalar drift = dem_->time() - timeOffset_ - mesh_.time().value();
    if (mag(drift) > 1e-6*dtDEM*nSteps + 1e-12)
    {
        FatalErrorInFunction
            << "LIGGGHTS time " << dem_->time() << " s and CFD time "
            << mesh_.time().value() << " s (offset " << timeOffset_
            << " s at the start) have drifted apart by " << drift
            << " s: does the DEM input run steps of its own?"
            << exit(FatalError);
    }

    timeSinceCoupling_ = 0;
    stepsSinceCoupling_ = 0;
}


void Foam::particleCouplings::DEM::ramp(volScalarField& particleFraction)
{
    const scalar dt = mesh_.time().deltaTValue();

    if (rampLeft_ > 0)
    {
        // The change spread over the ramp's time in proportion to each
        // step's length: d(eps)/dt the same in every step of it.  Only
        // durations: a restart (whose time is read as its name) repeats
        // it to the bit
        scalarField& sp = particleFraction.primitiveFieldRef();
        if (dt < rampLeft_*(1 - 1e-9))
        {
            sp += (fractionTarget_ - sp)*(dt/rampLeft_);
            rampLeft_ -= dt;
        }
        else
        {
            sp = fractionTarget_;
            rampLeft_ = 0;
        }
        particleFraction.correctBoundaryConditions();
    }
}


void Foam::particleCouplings::DEM::handOver()
{
    if (impulseTime_ > 0)
    {
        F_ = impulse_/impulseTime_;
        impulse_ = Zero;
        impulseTime_ = 0;
        pushFluidForce(F_);
    }
    coupleNext_ = true;
    endThis_ = false;
}


bool Foam::particleCouplings::DEM::atCoupling() const
{
    return !started_ || (coupleNext_ && stepsSinceCoupling_ == 0);
}


bool Foam::particleCouplings::DEM::readFraction
(
    volScalarField& particleFraction
) const
{
    // From a written time: the solid fraction the fluid saw then, which
    // lags the grains' by up to an interval (the ramp continues from it)
    IOobject io
    (
        particleFraction.name(),
        mesh_.time().timeName(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!restarted_ || !io.typeHeaderOk<volScalarField>(true))
    {
        return false;
    }

    const volScalarField written(io, mesh_);
    particleFraction.primitiveFieldRef() = written.primitiveField();
    particleFraction.correctBoundaryConditions();
    Info<< "DEM: the fluid's particle solid fraction of time "
        << mesh_.time().timeName() << " read (couplings every "
        << couplingInterval_ << " steps: it lags the grains')" << endl;
    return true;
}


void Foam::particleCouplings::DEM::endInterval()
{
    handOver();
    endNext_ = true;
}


Foam::tmp<Foam::scalarField>
Foam::particleCouplings::DEM::mappedFraction() const
{
    tmp<scalarField> tsp(new scalarField(mesh_.nCells(), Zero));
    scalarField& sp = tsp.ref();
    const scalarField& Vc = mesh_.V();
    forAll(rCells_, j)
    {
        const labelList& cells = rCells_[j];
        const scalarList& w = rWeights_[j];
        forAll(cells, k)
        {
            sp[cells[k]] += rV_[j]*w[k]/Vc[cells[k]];
        }
    }
    return tsp;
}


void Foam::particleCouplings::DEM::setFraction
(
    volScalarField& particleFraction,
    const bool first
)
{
    // With couplings every N > 1 steps the fluid's solid fraction reaches
    // the particles' at a constant rate over the time the change took (not
    // in one step, as an N-fold d(eps)/dt): it lags theirs by up to an
    // interval
    if (couplingInterval_ == 1 || (first && !readFraction(particleFraction)))
    {
        particleFraction.primitiveFieldRef() = mappedFraction();
        particleFraction.correctBoundaryConditions();
    }
    else if (!first)
    {
        // From the start of this step, over the time the change took and
        // what the last ramp had left (a coupling sooner than planned)
        fractionTarget_ = mappedFraction();
        rampLeft_ += lastRun_.T;
        ramp(particleFraction);
    }
}


void Foam::particleCouplings::DEM::advance(volScalarField& particleFraction)
{
    clockTime timer;

    // A write time couples at once, so that the grains and the force
    // written are of that time (the fluid's solid fraction is written as
    // it is, and read back by a restart)
    const bool end = endNext_ || mesh_.time().writeTime();
    const bool first = !started_;

    if (started_)
    {
        timeSinceCoupling_ += mesh_.time().deltaTValue();
        ++stepsSinceCoupling_;

        if (!coupleNext_ && !end)
        {
            // Between couplings the particles stay where they are; the
            // fluid's solid fraction moves on towards theirs
            ramp(particleFraction);
            return;
        }
        if (!coupleNext_)
        {
            handOver();
        }

        advanceDEM();
        coupleNext_ = false;
        endNext_ = false;
        endThis_ = end;
    }

    timeDEM_ = timer.timeIncrement();
    exchangeTime_ = 0;

    // The new particles, routed and mapped; those LIGGGHTS deleted itself
    // counted
    const label nBefore = nGlobal_;
    const label maxTagBefore = maxTag_;
    readParticles();
    if (started_)
    {
        writeBudget();
        countVanished(nBefore, maxTagBefore);
    }
    route();
    locate();

    // Particles that have left the fluid mesh (through an open boundary)
    // are removed from LIGGGHTS and counted
    if (started_ && nLost_)
    {
        removeLost();
        readParticles();
        route();
        locate();
    }
    started_ = true;

    setFraction(particleFraction, first);

    K_.setSize(tag_.size(), Zero);
    F_.setSize(tag_.size(), Zero);
    Fdrag_.setSize(tag_.size(), Zero);
    impulse_.setSize(tag_.size(), Zero);
    reaction_.setSize(tag_.size(), Zero);

    timeMap_ = timer.timeIncrement() - exchangeTime_;
}


void Foam::particleCouplings::DEM::setExchange
(
    const fluidState& fluid,
    const volScalarField& epsP,
    volScalarField& Ksl,
    volVectorField& KslUp
)
{
    clockTime timer;
    const scalar exchange0 = exchangeTime_;

    if (stepsSinceCoupling_ == 0)
    {
        // The fluid at the particles: weighted averages over their cells
        List<vector> U(cellAverage(fluid.U));
        List<vector> props(nRemote_, Zero);
        forAll(props, j)
        {
            const labelList& cells = rCells_[j];
            const scalarList& w = rWeights_[j];
            forAll(cells, k)
            {
                const label c = cells[k];
                props[j] +=
                    w[k]*vector(epsP[c], fluid.rho[c], fluid.mu[c]);
            }
        }
        reverseSum(U);
        reverseSum(props);

        Uf_ = U;
        epsP_.setSize(tag_.size());
        rhoF_.setSize(tag_.size());
        muF_.setSize(tag_.size());

        forAll(K_, i)
        {
            epsP_[i] = props[i].x();
            rhoF_[i] = props[i].y();
            muF_[i] = props[i].z();

            K_[i] =
                found_[i] > 0
              ? drag_->K
                (
                    epsP_[i], d_[i], rhoF_[i], muF_[i], mag(Uf_[i] - Up_[i])
                )
              : 0;
        }

        checkResponseTime();
    }

    // Spread K V_p (and the explicit reaction of the last step) over the
    // particles' cells
    scalarField rK(K_);
    vectorField rReaction(reaction_);
    distribute(rK);
    distribute(rReaction);
    reactionApplied_ = gSum(reaction_);
    reaction_ = Zero;

    scalarField& Ki = Ksl.primitiveFieldRef();
    vectorField& KUpi = KslUp.primitiveFieldRef();
    Ki = 0;
    KUpi = Zero;

    const scalarField& Vc = mesh_.V();
    forAll(rCells_, j)
    {
        const labelList& cells = rCells_[j];
        const scalarList& w = rWeights_[j];
        const scalar KV = rK[j]*rV_[j];
        forAll(cells, k)
        {
            const label c = cells[k];
            Ki[c] += KV*w[k]/Vc[c];
            KUpi[c] += (KV*rUp_[j] - rReaction[j])*w[k]/Vc[c];
        }
    }
    Ksl.correctBoundaryConditions();
    KslUp.correctBoundaryConditions();

    timeForces_ = timer.timeIncrement() - (exchangeTime_ - exchange0);

    // The fluid solve starts now
    fluidTimer_.timeIncrement();
}


void Foam::particleCouplings::DEM::afterFluidSolve
(
    const fluidState& fluid,
    const volScalarField& epsP,
    const volScalarField& Ksl,
    const volVectorField& KslUp
)
{
    timeFluid_ = fluidTimer_.timeIncrement();
    clockTime timer;
    const scalar exchange0 = exchangeTime_;

    // Gravity, for the grains' momentum budget
    lastRun_.g = fluid.g;

    // The solved fluid at the particles
    List<vector> U(cellAverage(fluid.U));
    List<vector> gradp(cellAverage(fluid.gradp));
    reverseSum(U);
    reverseSum(gradp);
    Uf_ = U;
    gradp_ = gradp;

    // Drag: exactly what the fluid received, with the opposite sign
    forAll(Fdrag_, i)
    {
        Fdrag_[i] = V_[i]*K_[i]*(Uf_[i] - Up_[i]);
    }

    vectorField F(Fdrag_);
    vectorField reaction(tag_.size(), Zero);
    const particleForce::state s
    {
        tag_, V_, Up_, Uf_, gradp_, rhoF_, rhoP_, fluid.g,
        mesh_.time().deltaTValue()
    };
    for (const bool last : {false, true})
    {
        for (particleForce& f : forces_)
        {
            if (f.afterOthers() == last)
            {
                f.add(s, F, reaction);
            }
        }
    }
    forAll(found_, i)
    {
        if (!(found_[i] > 0))
        {
            F[i] = Zero;
            reaction[i] = Zero;
        }
    }
    reaction_ += reaction;

    const Time& runTime = mesh_.time();
    if (runTime.timeIndex() == runTime.startTimeIndex())
    {
        // Before the first step: the forces of the starting state, unless
        // LIGGGHTS restarted with the forces it had then; the first step
        // couples
        F_ = F;
        if (!restarted_)
        {
            pushFluidForce(F_);
        }
        coupleNext_ = true;
    }
    else
    {
        // Mean force over the steps since the last hand-over
        const scalar dt = runTime.deltaTValue();
        impulse_ += dt*F;
        impulseTime_ += dt;

        if (stepsSinceCoupling_ + 1 >= couplingInterval_ || endThis_)
        {
            handOver();
        }
    }

    // Momentum balance of the exchange: the fluid received, through Ksl
    // and KslUp, the drag reversed plus last step's explicit reaction
    const vector dragParticles = gSum(Fdrag_);
    const vector totalParticles = gSum(F);
    const vector dragFluid =
        gSum
        (
            (
                KslUp.primitiveField()
              - Ksl.primitiveField()*fluid.U.primitiveField()
            )*mesh_.V().field()
        )
      + reactionApplied_;
    const scalar scale = max(mag(dragParticles), VSMALL);

    timeForces_ += timer.timeIncrement() - (exchangeTime_ - exchange0);

    Info<< "DEM coupling: " << nGlobal_ << " particles";
    if (nLost_)
    {
        Info<< " (" << nLost_ << " outside the mesh)";
    }
    if (nRemoved_)
    {
        Info<< ", " << nRemoved_ << " removed after leaving the mesh";
    }
    Info<< ", min(eps_p) " << gMin(epsP.primitiveField()) << nl
        << "    fluid force on particles " << totalParticles
        << " N, drag " << dragParticles << " N" << nl
        << "    drag on the fluid " << dragFluid
        << " N, balance |particles + fluid|/|drag| = "
        << mag(dragParticles + dragFluid)/scale << nl
        << "    time: DEM " << timeDEM_ << " s, mapping " << timeMap_
        << " s, forces " << timeForces_ << " s, exchange " << exchangeTime_
        << " s, fluid " << timeFluid_ << " s" << endl;


}


// ************************************************************************* //
