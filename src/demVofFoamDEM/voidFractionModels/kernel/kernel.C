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
#include "cellLocator.H"
#include "checkKeywords.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace voidFractionModels
{
    defineTypeNameAndDebug(kernel, 0);
    addToRunTimeSelectionTable(voidFractionModel, kernel, dictionary);
}
} // End namespace demVof
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::voidFractionModels::kernel::kernel(const dictionary& dict)
:
    voidFractionModel(dict),
    radiusRatio_
    (
        demVof::readBounded(dict, "radiusRatio", 2, 1, 100, true, true)
    ),
    looseRadiusRatio_
    (
        demVof::readBounded
        (
            dict, "looseRadiusRatio", max(6, radiusRatio_), 1, 100, true, true
        )
    ),
    packedFraction_
    (
        demVof::readBounded(dict, "packedFraction", 0.3, 0, 1, false, true)
    ),
    cellRatio_
    (
        demVof::readBounded(dict, "cellRatio", 1, 1, 100, true, true)
    ),
    interiorRatio_
    (
        demVof::readBounded(dict, "interiorRatio", 1, 1, 10, true, true)
    ),
    edgeMoment_
    (
        demVof::readBounded(dict, "edgeMoment", 0.2, 0, 1, false, true)
    )
{
    demVof::checkKeywords
    (
        dict,
        wordList
        ({
            "type", "minimum", "staticMinimum", "radiusRatio",
            "looseRadiusRatio", "packedFraction", "cellRatio",
            "interiorRatio", "edgeMoment"
        })
    );

    if (looseRadiusRatio_ < radiusRatio_)
    {
        FatalIOErrorInFunction(dict)
            << "looseRadiusRatio " << looseRadiusRatio_ << " is below"
            << " radiusRatio " << radiusRatio_ << nl
            << "    Allowed: looseRadiusRatio >= radiusRatio (equal: the"
            << " radius does not depend on the neighbours)"
            << exit(FatalIOError);
    }

    if (interiorRatio_*radiusRatio_ > looseRadiusRatio_)
    {
        FatalIOErrorInFunction(dict)
            << "interiorRatio " << interiorRatio_ << " spreads a packed"
            << " particle over " << interiorRatio_*radiusRatio_
            << " radii, more than looseRadiusRatio " << looseRadiusRatio_
            << nl
            << "    Allowed: 1 <= interiorRatio <= looseRadiusRatio/"
            << "radiusRatio (" << looseRadiusRatio_/radiusRatio_ << ")"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::demVof::voidFractionModels::kernel::spreadRadius
(
    const scalar r,
    const scalar Delta
) const
{
    return max(radiusRatio_*r, cellRatio_*Delta);
}


Foam::scalar Foam::demVof::voidFractionModels::kernel::maxDiameterRatio() const
{
    return 4;
}


Foam::scalar Foam::demVof::voidFractionModels::kernel::reach
(
    const scalar r,
    const scalar Delta
) const
{
    return spreadRadius(r, Delta);
}


void Foam::demVof::voidFractionModels::kernel::cellWeights
(
    const cellLocator& locator,
    const point& x,
    const scalar R,
    const label centreCell,
    DynamicList<label>& cells,
    DynamicList<scalar>& weights
) const
{
    locator.cellsNear(x, R, cells);

    const polyMesh& mesh = locator.mesh();
    const pointField& cc = mesh.cellCentres();
    const scalarField& V = mesh.cellVolumes();

    weights.setSize(cells.size());
    forAll(cells, i)
    {
        const scalar q2 = magSqr(cc[cells[i]] - x)/sqr(R);
        weights[i] = V[cells[i]]*pow3(1 - q2);
    }

    // No cell centre within reach (a very skewed cell): the centre's cell,
    // at the kernel's peak value
    if (cells.empty() && centreCell >= 0)
    {
        cells.append(centreCell);
        weights.append(V[centreCell]);
    }
}


// ************************************************************************* //
