// Run controls of the time loop: stop signals, the last written time (for
// the messages on divergence), memory use, the initial liquid volume
std::signal(SIGTERM, demVofStopHandler);
std::signal(SIGINT, demVofStopHandler);
{
    struct sigaction fpe;
    std::memset(&fpe, 0, sizeof(fpe));
    fpe.sa_handler = demVofFpeHandler;
    sigemptyset(&fpe.sa_mask);
    ::sigaction(SIGFPE, &fpe, &demVofOldFpe);
}

word lastWrite(runTime.timeName());

#include "reportMemory.H"

const scalar liquidVolume0 =
    gSum(eps.primitiveField()*alpha1.primitiveField()*mesh.V().field());

demVofSetFpeMessage(runTime.timeName(), lastWrite);

// deltaT of controlDict as last read: an edit during a run with a fixed
// time step takes effect at the next step (readRunControls.H)
scalar dictDeltaT(runTime.controlDict().get<scalar>("deltaT"));
