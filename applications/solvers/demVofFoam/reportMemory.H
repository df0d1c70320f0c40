// Resident memory now and its peak so far (VmRSS, VmHWM of
// /proc/self/status), the largest of all ranks [MB]
{
    label rss = 0, hwm = 0;
    {
        IFstream is("/proc/self/status");
        string line;
        while (is.good() && is.getLine(line))
        {
            const auto kB = [&line](const char* key) -> label
            {
                return
                    line.starts_with(key)
                  ? label(std::atol(line.c_str() + std::strlen(key)))
                  : label(-1);
            };
            rss = max(rss, kB("VmRSS:"));
            hwm = max(hwm, kB("VmHWM:"));
        }
    }
    Info<< "Memory at t = " << runTime.timeName() << ": resident "
        << returnReduce(rss, maxOp<label>())/1024 << " MB, peak resident "
        << returnReduce(hwm, maxOp<label>())/1024 << " MB"
        << " (largest of the ranks)" << nl << endl;
}
