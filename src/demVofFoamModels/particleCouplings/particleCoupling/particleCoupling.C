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

#include "particleCoupling.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
    defineTypeNameAndDebug(particleCoupling, 0);
    defineRunTimeSelectionTable(particleCoupling, dictionary);
} // End namespace demVof
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::particleCoupling::particleCoupling
(
    const fvMesh& mesh,
    const dictionary& couplingDict
)
:
    mesh_(mesh),
    couplingDict_(couplingDict)
{}


// ************************************************************************* //
