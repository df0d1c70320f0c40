// Every function object of controlDict's functions must be running:
// OpenFOAM drops one that fails to start (its output directory not
// writable, a bad entry) with a warning only, and its data files would be
// missing without an error
if (runTime.functionObjects().status())
{
    const dictionary& functions =
        runTime.controlDict().subOrEmptyDict("functions");

    for (const entry& e : functions)
    {
        if
        (
            e.isDict()
         && e.dict().found("type")
         && e.dict().lookupOrDefault<bool>("enabled", true)
         && runTime.functionObjects().findObjectID(e.keyword()) < 0
        )
        {
            FatalIOErrorInFunction(functions)
                << "The function object '" << e.keyword() << "' of "
                << runTime.controlDict().name() << " did not start (the"
                << " warning above says why: an output directory that"
                << " cannot be written, a bad entry); its data would be"
                << " missing" << exit(FatalIOError);
        }
    }
}
