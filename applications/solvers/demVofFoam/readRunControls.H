// Controls of controlDict that OpenFOAM's readTimeControls.H does not read
const scalar maxAlphaCo
(
    runTime.controlDict().lookupOrDefault<scalar>("maxAlphaCo", 1)
);

// A larger velocity (or a non-finite one) stops the run: checkDivergence.H
const scalar maxVelocity
(
    runTime.controlDict().lookupOrDefault<scalar>("maxVelocity", 1e3)
);

// A fixed time step edited in controlDict during the run: used from this
// step on (OpenFOAM's Time would ignore it once the solver has set one)
if (!adjustTimeStep && runTime.controlDict().found("deltaT"))
{
    const scalar dt = runTime.controlDict().get<scalar>("deltaT");
    if (dt != dictDeltaT)
    {
        dictDeltaT = dt;
        const scalar allowed = solids.constrainDeltaT(dt);
        if (mag(allowed - dt) > 1e-9*dt)
        {
            FatalIOErrorInFunction(runTime.controlDict())
                << "deltaT = " << dt << " (edited in "
                << runTime.controlDict().name() << " during the run) is"
                << " not a whole multiple of the DEM time step: the nearest"
                << " allowed is " << allowed << exit(FatalIOError);
        }
        runTime.setDeltaT(dt, false);
        Info<< "deltaT = " << dt << " s from " << runTime.controlDict().name()
            << endl;
    }
}

#include "checkFunctionObjects.H"
