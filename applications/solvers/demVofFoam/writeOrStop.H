// Write (at write times), or write now and stop after a stop signal; the
// decision is the same on every rank
if (returnReduce(label(demVofStopSignal), maxOp<label>()))
{
    Info<< nl << "Signal received: writing time " << runTime.timeName()
        << " and stopping" << nl << endl;
    runTime.writeAndEnd();
}
else
{
    runTime.write();
}

if (runTime.writeTime())
{
    lastWrite = runTime.timeName();
    #include "reportMemory.H"
}
