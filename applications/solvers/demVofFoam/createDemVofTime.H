// OpenFOAM's Time with complete-or-incomplete write times; a start time
// written by a run must be complete (checked before anything is read)
Foam::Info<< "Create time\n" << Foam::endl;

Foam::demVof::demVofTime runTime(Foam::Time::controlDictName, args);

runTime.checkStartTime(args.found("acceptUnmarkedTime"));
