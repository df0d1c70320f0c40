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

#include "halfSpace.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace solidRegions
{
    defineTypeNameAndDebug(halfSpace, 0);
    addToRunTimeSelectionTable(solidRegion, halfSpace, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::solidRegions::halfSpace::halfSpace(const dictionary& dict)
:
    solidRegion(dict)
{
    region_.setSize(1, readHalfSpace(dict));
}


// ************************************************************************* //
