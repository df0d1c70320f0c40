// A velocity that is not finite, or above maxVelocity (controlDict,
// default 1000 m/s), stops the run before anything of this step is
// written: the last written time stays as it was
{
    const scalar Umax = gMax(mag(U.primitiveField())());

    if (!std::isfinite(Umax) || Umax > maxVelocity)
    {
        FatalErrorInFunction
            << "The fluid velocity diverged at t = " << runTime.timeName()
            << ": max |U| = " << Umax << " m/s (maxVelocity "
            << maxVelocity << " in " << runTime.controlDict().name()
            << ")." << nl
            << "    The last written time, " << lastWrite
            << ", is kept as it was; reduce maxCo or deltaT and restart"
            << " from it" << exit(FatalError);
    }
}
