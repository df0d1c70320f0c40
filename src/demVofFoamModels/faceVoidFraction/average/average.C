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

#include "average.H"
#include "midPoint.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace faceVoidFractions
{
    defineTypeNameAndDebug(average, 0);
    addToRunTimeSelectionTable(faceVoidFraction, average, dictionary);
}
} // End namespace demVof
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::faceVoidFractions::average::average
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    faceVoidFraction(dict, mesh)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::surfaceScalarField>
Foam::demVof::faceVoidFractions::average::interpolate
(
    const volScalarField& eps,
    const surfaceScalarField&
) const
{
    // OpenFOAM's midPoint scheme: the mean of the two cells
    return midPoint<scalar>(mesh_).interpolate(eps);
}


// ************************************************************************* //
