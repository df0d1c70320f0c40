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
    The DEM coupling's run: the CFD step it allows, LIGGGHTS advanced over
    each coupling interval, the grains' solid fraction, the fluid at the
    grains and the forces exchanged (the set-up is in DEM.C, the output in
    DEMIO.C).

\*---------------------------------------------------------------------------*/

#include "DEM.H"
#include "volFields.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demVof::particleCouplings::DEM::advanceDEM()
{
    // The fluid force of the interval (its mean over the interval) was
    // handed over at its last step
    const scalar dtDEM = dem_->timeStep();
    const scalar n = timeSinceCoupling_/dtDEM;
    label nSteps = label(std::round(n));

    // Before a write time or endTime the interval may end with a shorter
    // DEM step (constrainDeltaT): then what is left to that time is a
    // whole number of DEM steps
    scalar partial = 0;
    if (mag(n - nSteps) > 1e-6*max(n, scalar(1)))
    {
        const scalar t = mesh_.time().value();
        const scalar left = (nextLanding(t - 0.5*dtDEM) - t)/dtDEM;
        if (mag(left - std::round(left)) < 1e-6*max(left, scalar(1)))
        {
            nSteps = label(std::floor(n));
            partial = timeSinceCoupling_ - nSteps*dtDEM;
        }
    }

    if (!partial && (nSteps < 1 || mag(n - nSteps) > 1e-6*n))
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

    balance_->update(dem_());
    dem_->advance(nSteps);
    if (partial > 0)
    {
        dem_->advanceShort(partial);
    }

    const scalar drift = dem_->time() - timeOffset_ - mesh_.time().value();
    if (mag(drift) > 1e-6*dtDEM*(nSteps + 1) + 1e-12)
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


void Foam::demVof::particleCouplings::DEM::updateParticles(const bool first)
{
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
    mapParticles();

    // Particles that have left the fluid mesh (through an open boundary)
    // are removed from LIGGGHTS and counted
    if (started_ && nLost_)
    {
        removeLost();
        readParticles();
        mapParticles();
    }
}


void Foam::demVof::particleCouplings::DEM::ramp
(
    volScalarField& particleFraction
)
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


void Foam::demVof::particleCouplings::DEM::setFraction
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
        particleFraction.primitiveFieldRef() = map_->spread(V_);
        particleFraction.correctBoundaryConditions();
    }
    else if (!first)
    {
        // From the start of this step, over the time the change took and
        // what the last ramp had left (a coupling sooner than planned)
        fractionTarget_ = map_->spread(V_);
        rampLeft_ += lastRun_.T;
        ramp(particleFraction);
    }
}


void Foam::demVof::particleCouplings::DEM::fluidAtParticles
(
    const fluidState& fluid,
    const volScalarField& epsP
)
{
    // The fluid at the particles: weighted averages over their cells; the
    // drag coefficient per unit volume is the real grains' (d/f)
    Uf_ = map_->average(fluid.U.primitiveField());

    // eps_p, rho and mu together, in one sum over the ranks
    const vectorField props
    (
        map_->averageOf<vector>
        (
            [&](const label c)
            {
                return vector(epsP[c], fluid.rho[c], fluid.mu[c]);
            }
        )
    );

    epsP_.setSize(tag_.size());
    rhoF_.setSize(tag_.size());
    muF_.setSize(tag_.size());

    const scalarField& found = map_->found();
    forAll(K_, i)
    {
        epsP_[i] = props[i].x();
        rhoF_[i] = props[i].y();
        muF_[i] = props[i].z();

        K_[i] =
            found[i] > 0
          ? drag_->K
            (
                epsP_[i], dGrain_[i], rhoF_[i], muF_[i],
                mag(Uf_[i] - Up_[i])
            )
          : 0;
    }
}


Foam::tmp<Foam::vectorField> Foam::demVof::particleCouplings::DEM::fluidForce
(
    const fluidState& fluid
)
{
    // The solved fluid at the particles
    Uf_ = map_->average(fluid.U.primitiveField());
    gradp_ = map_->average(fluid.gradp.primitiveField());

    // Drag: exactly what the fluid received, with the opposite sign
    forAll(Fdrag_, i)
    {
        Fdrag_[i] = V_[i]*K_[i]*(Uf_[i] - Up_[i]);
    }

    tmp<vectorField> tF(new vectorField(Fdrag_));
    vectorField& F = tF.ref();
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

    const scalarField& found = map_->found();
    forAll(found, i)
    {
        if (!(found[i] > 0))
        {
            F[i] = Zero;
            reaction[i] = Zero;
        }
    }
    reaction_ += reaction;

    return tF;
}


void Foam::demVof::particleCouplings::DEM::holdForce(const vectorField& F)
{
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
}


void Foam::demVof::particleCouplings::DEM::handOver()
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



// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::demVof::particleCouplings::DEM::nextLanding
(
    const scalar t
) const
{
    const Time& runTime = mesh_.time();
    scalar target = runTime.endTime().value();

    // The write times of a run-time writeControl, counted from the start
    // time as OpenFOAM counts them
    const word control =
        runTime.controlDict().getOrDefault<word>("writeControl", "timeStep");
    if
    (
        control == "runTime" || control == "adjustable"
     || control == "adjustableRunTime"
    )
    {
        const scalar interval =
            runTime.controlDict().get<scalar>("writeInterval");
        const scalar t0 = runTime.startTime().value();
        if (interval > 0)
        {
            const scalar k = std::floor((t - t0)/interval + 1e-9);
            target = min(target, t0 + (k + 1)*interval);
        }
    }
    return target;
}


Foam::scalar Foam::demVof::particleCouplings::DEM::constrainDeltaT
(
    const scalar deltaT,
    const bool land,
    const scalar allowed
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

    // Growing: at least one DEM step more when the Courant numbers allow
    // it (flooring 1.2 n gives n again for n < 5, and after a step shortened
    // to land on a write time)
    const scalar nNow = std::floor(runTime.deltaTValue()/dtDEM*(1 + 1e-9));
    if
    (
        allowed > 0
     && deltaT > runTime.deltaTValue()*(1 + 1e-9)
     && n <= nNow
     && (nNow + 1)*dtDEM <= allowed*(1 + 1e-9)
    )
    {
        n = nNow + 1;
    }

    if (!land)
    {
        return n*dtDEM;
    }

    // End on the next write time or endTime (else OpenFOAM writes or stops
    // on the step that crosses it): the last step takes what is left; the
    // one before, when what is left is less than two steps, the part of a
    // DEM step by which the DEM step does not divide it (a shorter DEM
    // step, advanceDEM) and half of the whole DEM steps, so that the last
    // step is at least as long (OpenFOAM writes on a step that ends within
    // half of it before the write time)
    // (tol: the part of a DEM step below which what is left counts as
    // whole DEM steps, the same in both branches, so that round-off in
    // the time cannot give a step of nothing)
    const scalar tol = 1e-7;
    const scalar rest = nextLanding(runTime.value()) - runTime.value();
    const scalar left = rest/dtDEM;
    if (left > tol && left <= n + tol)
    {
        return rest;
    }
    else if (left > n + tol && left < 2*n)
    {
        const scalar whole = std::floor(left + tol);
        const scalar part = left - whole;
        const scalar first =
            (part > tol ? part : scalar(0)) + std::floor(0.5*whole);
        return first > tol ? first*dtDEM : rest;
    }
    return n*dtDEM;
}


bool Foam::demVof::particleCouplings::DEM::atCoupling() const
{
    return !started_ || (coupleNext_ && stepsSinceCoupling_ == 0);
}


void Foam::demVof::particleCouplings::DEM::endInterval()
{
    handOver();
    endNext_ = true;
}


void Foam::demVof::particleCouplings::DEM::advance
(
    volScalarField& particleFraction
)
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
    exchangeStart_ = map_->exchangeTime();

    updateParticles(first);
    started_ = true;

    setFraction(particleFraction, first);

    K_.setSize(tag_.size(), Zero);
    F_.setSize(tag_.size(), Zero);
    Fdrag_.setSize(tag_.size(), Zero);
    impulse_.setSize(tag_.size(), Zero);
    reaction_.setSize(tag_.size(), Zero);

    timeMap_ = timer.timeIncrement() - exchangeTime();
}


void Foam::demVof::particleCouplings::DEM::setExchange
(
    const fluidState& fluid,
    const volScalarField& epsP,
    volScalarField& Ksl,
    volVectorField& KslUp
)
{
    clockTime timer;
    const scalar exchange0 = exchangeTime();

    if (stepsSinceCoupling_ == 0)
    {
        fluidAtParticles(fluid, epsP);
        checkResponseTime();
    }

    // Spread K V_p (and the explicit reaction of the last step) over the
    // particles' cells, with the weights of their sample of the fluid
    const scalarField KV(K_*V_);
    reactionApplied_ = gSum(reaction_);
    Ksl.primitiveFieldRef() = map_->spread(KV, true);
    KslUp.primitiveFieldRef() =
        map_->spread(vectorField(KV*Up_ - reaction_), true);
    reaction_ = Zero;
    Ksl.correctBoundaryConditions();
    KslUp.correctBoundaryConditions();

    timeForces_ = timer.timeIncrement() - (exchangeTime() - exchange0);

    // The fluid solve starts now
    fluidTimer_.timeIncrement();
}


void Foam::demVof::particleCouplings::DEM::afterFluidSolve
(
    const fluidState& fluid,
    const volScalarField& epsP,
    const volScalarField& Ksl,
    const volVectorField& KslUp
)
{
    timeFluid_ = fluidTimer_.timeIncrement();
    clockTime timer;
    const scalar exchange0 = exchangeTime();

    // Gravity, for the grains' momentum budget
    lastRun_.g = fluid.g;

    const vectorField F(fluidForce(fluid));
    holdForce(F);

    // What the fluid received, through Ksl and KslUp: the drag reversed
    // plus last step's explicit reaction
    const vector dragFluid =
        gSum
        (
            (
                KslUp.primitiveField()
              - Ksl.primitiveField()*fluid.U.primitiveField()
            )*mesh_.V().field()
        )
      + reactionApplied_;

    timeForces_ += timer.timeIncrement() - (exchangeTime() - exchange0);

    report(F, epsP, dragFluid);
}


// ************************************************************************* //
