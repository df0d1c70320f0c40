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

#include "voidFractionModel.H"
#include "cellLocator.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
    defineTypeNameAndDebug(voidFractionModel, 0);
    defineRunTimeSelectionTable(voidFractionModel, dictionary);
} // End namespace demVof
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::demVof::voidFractionModel::setBallPoints
(
    const label nShells,
    const label nDirections
)
{
    const label nPieces = 1 + nShells*nDirections;

    unitPoints_.setSize(nPieces);
    fractions_.setSize(nPieces, 1.0/nPieces);

    unitPoints_[0] = Zero;

    const scalar golden = constant::mathematical::pi*(3 - ::sqrt(5.0));

    label pointi = 1;
    for (label shell = 1; shell <= nShells; ++shell)
    {
        // Shell between the balls holding (1 + (shell-1) n) and
        // (1 + shell n) pieces; the point at its median radius
        const scalar vIn = scalar(1 + (shell - 1)*nDirections)/nPieces;
        const scalar vOut = scalar(1 + shell*nDirections)/nPieces;
        const scalar radius = ::cbrt(0.5*(vIn + vOut));

        // Spiral points on the sphere, turned from shell to shell
        const scalar turn = shell*golden/nShells;
        for (label k = 0; k < nDirections; ++k)
        {
            const scalar z = 1 - (2*k + 1.0)/nDirections;
            const scalar rho = ::sqrt(max(0.0, 1 - z*z));
            const scalar phi = k*golden + turn;
            unitPoints_[pointi++] =
                radius*vector(rho*::cos(phi), rho*::sin(phi), z);
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::voidFractionModel::voidFractionModel(const dictionary&)
:
    unitPoints_(1, Zero),
    fractions_(1, 1.0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::demVof::voidFractionModel::reach
(
    const scalar r,
    const scalar Delta
) const
{
    return spreadRadius(r, Delta)*max(mag(unitPoints_));
}


void Foam::demVof::voidFractionModel::cellWeights
(
    const cellLocator& locator,
    const point& x,
    const scalar R,
    const label centreCell,
    DynamicList<label>& cells,
    DynamicList<scalar>& weights
) const
{
    cells.clear();
    weights.clear();

    // Every sub-volume in the centre's cell: an axis-aligned cell that
    // holds the whole spread sphere
    const vector span(vector::one*R*max(mag(unitPoints_)));
    if
    (
        centreCell >= 0
     && locator.isBox(centreCell)
     && locator.cellBox(centreCell).contains(x - span)
     && locator.cellBox(centreCell).contains(x + span)
    )
    {
        cells.append(centreCell);
        weights.append(1);
        return;
    }

    // Each sub-volume to the cell its point falls in
    label seed = centreCell;
    forAll(unitPoints_, k)
    {
        const label c = locator.findCell(x + R*unitPoints_[k], seed);
        if (c < 0)
        {
            continue;
        }
        seed = c;

        const label pos = cells.find(c);
        if (pos < 0)
        {
            cells.append(c);
            weights.append(fractions_[k]);
        }
        else
        {
            weights[pos] += fractions_[k];
        }
    }
}


// ************************************************************************* //
