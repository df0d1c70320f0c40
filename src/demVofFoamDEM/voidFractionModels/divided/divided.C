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

#include "divided.H"
#include "checkKeywords.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace voidFractionModels
{
    defineTypeNameAndDebug(divided, 0);
    addToRunTimeSelectionTable(voidFractionModel, divided, dictionary);
}
} // End namespace demVof
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::voidFractionModels::divided::divided(const dictionary& dict)
:
    voidFractionModel(dict)
{
    demVof::checkKeywords
    (
        dict,
        wordList({"type", "minimum", "staticMinimum"})
    );
    setBallPoints(2, 14);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::demVof::voidFractionModels::divided::spreadRadius
(
    const scalar r,
    const scalar
) const
{
    return r;
}


Foam::scalar Foam::demVof::voidFractionModels::divided::maxDiameterRatio() const
{
    return 1;
}


// ************************************************************************* //
