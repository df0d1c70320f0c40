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
    A function object's data file that cannot be written (postProcessing/
    not writable, a full disk) stops the run with its path: a missing series
    is never taken for a complete one.

\*---------------------------------------------------------------------------*/

#ifndef demVofCheckWritten_H
#define demVofCheckWritten_H

#include "OFstream.H"
#include "error.H"

namespace Foam
{
namespace demVof
{

inline void checkWritten(OFstream& os, const word& functionName)
{
    os.flush();
    if (!os.good())
    {
        FatalErrorInFunction
            << "The function object " << functionName << " cannot write "
            << os.name() << " (is postProcessing/ writable, the disk full?)"
            << exit(FatalError);
    }
}

} // End namespace demVof
} // End namespace Foam

#endif

// ************************************************************************* //
