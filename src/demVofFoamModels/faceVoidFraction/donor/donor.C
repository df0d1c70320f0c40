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

#include "donor.H"
#include "upwind.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace faceVoidFractions
{
    defineTypeNameAndDebug(donor, 0);
    addToRunTimeSelectionTable(faceVoidFraction, donor, dictionary);
}
} // End namespace demVof
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::faceVoidFractions::donor::donor
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    faceVoidFraction(dict, mesh)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::surfaceScalarField>
Foam::demVof::faceVoidFractions::donor::interpolate
(
    const volScalarField& eps,
    const surfaceScalarField& phi
) const
{
    // OpenFOAM's upwind scheme: the owner's value where phi >= 0
    return upwind<scalar>(mesh_, phi).interpolate(eps);
}


// ************************************************************************* //
