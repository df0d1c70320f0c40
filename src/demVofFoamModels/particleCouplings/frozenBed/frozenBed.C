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

#include "frozenBed.H"
#include "convexPolyhedron.H"
#include "cellBoxes.H"
#include "checkKeywords.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace particleCouplings
{
    defineTypeNameAndDebug(frozenBed, 0);
    addToRunTimeSelectionTable(particleCoupling, frozenBed, dictionary);
}
} // End namespace demVof
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demVof::particleCouplings::frozenBed::boxFractions
(
    const vector& shift,
    scalarField& sp
) const
{
    sp = 0;

    const scalarField& V = mesh_.V();

    forAll(boxes_, boxi)
    {
        const boundBox bb
        (
            boxes_[boxi].min() + shift, boxes_[boxi].max() + shift
        );
        const List<convexPolyhedron::halfSpace> region
        (
            convexPolyhedron::box(bb.min(), bb.max())
        );

        forAll(cellBb_, celli)
        {
            const boundBox& cbb = cellBb_[celli];

            if (!bb.overlaps(cbb))
            {
                continue;
            }

            scalar frac = 1;
            if (!bb.contains(cbb))
            {
                frac =
                    convexPolyhedron::cellVolumeInside(mesh_, celli, region)
                   /V[celli];
            }

            sp[celli] += boxFraction_[boxi]*min(frac, scalar(1));
        }
    }
}


void Foam::demVof::particleCouplings::frozenBed::readRegions
(
    const dictionary& dict
)
{
    for (const dictionary& r : demVof::readNamedDicts(dict, "regions"))
    {
        demVof::checkKeywords
        (
            r,
            wordList({"min", "max", "solidFraction"})
        );

        const boundBox bb(r.get<point>("min"), r.get<point>("max"));
        if (bb.empty())
        {
            FatalIOErrorInFunction(r)
                << "Region " << r.name() << ": 'min' must be below"
                << " 'max' in every direction" << exit(FatalIOError);
        }

        boxes_.append(bb);
        boxFraction_.append
        (
            demVof::readBounded(r, "solidFraction", 0, 0, 1, false, false)
        );
    }

    cellBb_ = demVof::cellBoxes(mesh_);
}


void Foam::demVof::particleCouplings::frozenBed::readField
(
    const dictionary& dict
)
{
    if (moving())
    {
        FatalIOErrorInFunction(dict)
            << "A frozen bed read from the field particleFraction cannot"
            << " move; give 'regions' in " << dict.name()
            << " for a moving bed, or set 'velocity' to (0 0 0)"
            << exit(FatalIOError);
    }

    fieldBed_.reset
    (
        new volScalarField
        (
            IOobject
            (
                "particleFraction",
                mesh_.time().timeName(),
                mesh_,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_
        )
    );

    const scalar spMin = gMin(fieldBed_().primitiveField());
    const scalar spMax = gMax(fieldBed_().primitiveField());

    if (spMin < 0 || spMax >= 1)
    {
        FatalErrorInFunction
            << "Field " << fieldBed_().objectPath() << " has values in ["
            << spMin << ", " << spMax << "]; a particle solid fraction"
            << " must lie in [0, 1)" << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::particleCouplings::frozenBed::frozenBed
(
    const fvMesh& mesh,
    const dictionary& couplingDict
)
:
    particleCoupling(mesh, couplingDict),
    d_(demVof::readPositive(couplingDict.subDict("frozenBed"), "diameter")),
    velocity_
    (
        couplingDict.subDict("frozenBed").lookupOrDefault<vector>
        (
            "velocity",
            Zero
        )
    ),
    drag_(dragModel::New(demVof::modelDict(couplingDict, "drag"))),
    boxes_(),
    boxFraction_(),
    cellBb_(),
    fieldBed_()
{
    const dictionary& dict = couplingDict.subDict("frozenBed");

    demVof::checkKeywords(dict, wordList({"diameter", "velocity", "regions"}));

    if (dict.found("regions"))
    {
        readRegions(dict);
    }
    else
    {
        readField(dict);
    }

    Info<< "Frozen bed: particle diameter " << d_ << " m, velocity "
        << velocity_ << " m/s, "
        << (boxes_.size() ? "regions" : "field particleFraction") << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demVof::particleCouplings::frozenBed::advance
(
    volScalarField& particleFraction
)
{
    if (fieldBed_.valid())
    {
        particleFraction.primitiveFieldRef() = fieldBed_().primitiveField();
    }
    else
    {
        const vector shift = velocity_*mesh_.time().value();
        boxFractions(shift, particleFraction.primitiveFieldRef());
    }

    particleFraction.correctBoundaryConditions();
}


void Foam::demVof::particleCouplings::frozenBed::setExchange
(
    const fluidState& fluid,
    const volScalarField& epsP,
    volScalarField& Ksl,
    volVectorField& KslUp
)
{
    const volScalarField& sp =
        mesh_.lookupObject<volScalarField>("particleFraction");

    scalarField& K = Ksl.primitiveFieldRef();
    vectorField& KUp = KslUp.primitiveFieldRef();

    forAll(K, celli)
    {
        if (sp[celli] > 0)
        {
            const scalar magUr = mag(fluid.U[celli] - velocity_);

            K[celli] =
                sp[celli]
               *drag_->K
                (
                    epsP[celli],
                    d_,
                    fluid.rho[celli],
                    fluid.mu[celli],
                    magUr
                );
        }
        else
        {
            K[celli] = 0;
        }

        KUp[celli] = K[celli]*velocity_;
    }

    Ksl.correctBoundaryConditions();
    KslUp.correctBoundaryConditions();
}


// ************************************************************************* //
