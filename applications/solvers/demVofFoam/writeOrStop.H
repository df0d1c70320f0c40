// Write (at write times), or write now and stop after a stop signal; the
// decision is the same on every rank.  A time is written complete or left
// recognisably incomplete: its old completion record goes first, the new
// one last, after every file was written and checked (demVofTime)
{
    const bool stop =
        returnReduce(label(demVofStopSignal), maxOp<label>());

    if (stop && !runTime.writeTime() && !solids.atCoupling())
    {
        // Between two couplings: the next step couples, and is written
        Info<< nl << "Signal received: ending the coupling interval; the"
            << " next step is written and the run stops" << nl << endl;
        solids.endInterval();
    }
    else if (stop || runTime.writeTime())
    {
        runTime.beginWrite();

        bool ok = false;
        if (stop)
        {
            Info<< nl << "Signal received: writing time " << runTime.timeName()
                << " and stopping" << nl << endl;
            ok = runTime.writeAndEnd();
        }
        else
        {
            ok = runTime.write();
        }

        runTime.endWrite(ok, solids.writeRecord());

        lastWrite = runTime.timeName();
        #include "reportMemory.H"
    }
}
