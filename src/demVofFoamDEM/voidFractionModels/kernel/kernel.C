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

\*---------------------------------------------------------------------------*/

#include "kernel.H"
#include "checkKeywords.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace voidFractionModels
{
    defineTypeNameAndDebug(kernel, 0);
    addToRunTimeSelectionTable(voidFractionModel, kernel, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::voidFractionModels::kernel::kernel(const dictionary& dict)
:
    voidFractionModel(dict),
    radiusRatio_
    (
        demVof::readBounded(dict, "radiusRatio", 2, 1, 100, true, true)
    ),
    cellRatio_
    (
        demVof::readBounded(dict, "cellRatio", 1, 0, 100, true, true)
    )
{
    demVof::checkKeywords
    (
        dict,
        wordList
        ({
            "type", "minimum", "staticMinimum", "radiusRatio", "cellRatio",
            "nShells", "nDirections"
        })
    );

    const label nShells = dict.lookupOrDefault<label>("nShells", 4);
    const label nDirections = dict.lookupOrDefault<label>("nDirections", 32);
    if (nShells < 1 || nDirections < 6)
    {
        FatalIOErrorInFunction(dict)
            << "nShells (" << nShells << ") must be at least 1 and"
            << " nDirections (" << nDirections << ") at least 6 in "
            << dict.name() << exit(FatalIOError);
    }
    setBallPoints(nShells, nDirections);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::voidFractionModels::kernel::spreadRadius
(
    const scalar r,
    const scalar Delta
) const
{
    return max(radiusRatio_*r, cellRatio_*Delta);
}


Foam::scalar Foam::voidFractionModels::kernel::maxDiameterRatio() const
{
    return 4;
}


// ************************************************************************* //
