// Signal handling of the run (installed by createRunControls.H):
//
// - SIGTERM and SIGINT: write this time step's complete state (fields and,
//   with DEM, the particles and LIGGGHTS' restart) at the end of the step
//   and stop.  A second signal acts as usual.
// - SIGFPE (OpenFOAM traps floating point exceptions, FOAM_SIGFPE): say in
//   plain words what happened and which written time is intact, then hand
//   over to OpenFOAM's handler (stack trace, abort).
#include <csignal>
#include <cstring>
#include <unistd.h>

namespace
{

volatile std::sig_atomic_t demVofStopSignal = 0;

//- The message of a floating point exception, kept up to date every step
char demVofFpeMessage[1024] = "";

struct sigaction demVofOldFpe;

extern "C" void demVofStopHandler(int sig)
{
    demVofStopSignal = sig;
    std::signal(sig, SIG_DFL);
}

extern "C" void demVofFpeHandler(int sig)
{
    // Only async-signal-safe calls here
    const ssize_t n =
        ::write(STDERR_FILENO, demVofFpeMessage, std::strlen(demVofFpeMessage));
    static_cast<void>(n);

    ::sigaction(SIGFPE, &demVofOldFpe, nullptr);
    if
    (
        demVofOldFpe.sa_handler != SIG_DFL
     && demVofOldFpe.sa_handler != SIG_IGN
     && !(demVofOldFpe.sa_flags & SA_SIGINFO)
    )
    {
        demVofOldFpe.sa_handler(sig);
    }
    ::raise(sig);
}

//- Set the message for a floating point exception in the step to time t
void demVofSetFpeMessage(const std::string& t, const std::string& lastWrite)
{
    std::snprintf
    (
        demVofFpeMessage, sizeof(demVofFpeMessage),
        "\n--> demVofFoam: floating point exception (a NaN, an overflow or a"
        " division by zero) in the time step to t = %s.\n"
        "    The last written time, %s, is kept as it was; reduce maxCo or"
        " deltaT (or check the input) and restart from it.\n\n",
        t.c_str(), lastWrite.c_str()
    );
}

} // End anonymous namespace
