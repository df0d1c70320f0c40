// Resident memory now and its peak so far, the largest of all ranks [MB]
{
    const Pair<label> kB(demVof::processMemory());
    Info<< "Memory at t = " << runTime.timeName() << ": resident "
        << kB.first()/1024 << " MB, peak resident " << kB.second()/1024
        << " MB (largest of the ranks)" << nl << endl;
}
