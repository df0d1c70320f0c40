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

#include "minimum.H"
#include "localMin.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace faceVoidFractions
{
    defineTypeNameAndDebug(minimum, 0);
    addToRunTimeSelectionTable(faceVoidFraction, minimum, dictionary);
}
} // End namespace demVof
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::faceVoidFractions::minimum::minimum
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    faceVoidFraction(dict, mesh)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::surfaceScalarField>
Foam::demVof::faceVoidFractions::minimum::interpolate
(
    const volScalarField& eps,
    const surfaceScalarField&
) const
{
    // OpenFOAM's localMin scheme
    return localMin<scalar>(mesh_).interpolate(eps);
}


// ************************************************************************* //
