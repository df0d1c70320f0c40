/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | demVofFoam: DEM-VOF solid-liquid-gas flows
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912 and LIGGGHTS 3.8
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of demVofFoam, distributed under the terms of the
    GNU General Public License version 3 or later, as OpenFOAM is.

Description
    The resident memory of this process now and its peak so far (VmRSS,
    VmHWM of /proc/self/status) [kB], the largest of all ranks.

\*---------------------------------------------------------------------------*/

#ifndef demVofProcessMemory_H
#define demVofProcessMemory_H

#include "IFstream.H"
#include "Pair.H"
#include "PstreamReduceOps.H"
#include <cstdlib>
#include <cstring>

namespace Foam
{
namespace demVof
{

//- (resident, peak resident) [kB], the largest of the ranks
inline Pair<label> processMemory()
{
    label rss = 0, hwm = 0;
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
    return
        Pair<label>
        (
            returnReduce(rss, maxOp<label>()),
            returnReduce(hwm, maxOp<label>())
        );
}

} // End namespace demVof
} // End namespace Foam

#endif

// ************************************************************************* //
