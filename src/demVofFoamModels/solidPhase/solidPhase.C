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

#include "solidPhase.H"
#include "checkKeywords.H"
#include "zeroGradientFvPatchFields.H"
#include "linear.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

// An optional field: read (and written) if its file exists at the current
// time
static IOobject optionalField(const fvMesh& mesh, const word& name)
{
    IOobject io
    (
        name,
        mesh.time().timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    );

    if (!io.typeHeaderOk<volScalarField>(true))
    {
        io.readOpt() = IOobject::NO_READ;
        io.writeOpt() = IOobject::NO_WRITE;
    }

    return io;
}


static IOobject derivedField
(
    const fvMesh& mesh,
    const word& name,
    const bool write
)
{
    return IOobject
    (
        name,
        mesh.time().timeName(),
        mesh,
        IOobject::NO_READ,
        write ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    );
}

} // End namespace Foam


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::IOobject Foam::solidPhase::dictIO(const fvMesh& mesh)
{
    IOobject io
    (
        "couplingProperties",
        mesh.time().constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );

    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        io.readOpt() = IOobject::NO_READ;
    }

    return io;
}


void Foam::solidPhase::updateVoidFraction()
{
    const scalarField& so = solidFraction_.primitiveField();
    const scalarField& sp = particleFraction_.primitiveField();

    scalarField& epsPi = epsP_.primitiveFieldRef();
    scalarField eps(mesh_.nCells());

    label nFloored = 0;

    forAll(eps, celli)
    {
        const scalar open = 1 - so[celli];
        scalar epsp = 1 - sp[celli]/open;

        if (epsp < epsMin_)
        {
            epsp = epsMin_;
            ++nFloored;
        }

        epsPi[celli] = epsp;
        eps[celli] = open*epsp;
    }

    nFloored_ = returnReduce(nFloored, sumOp<label>());

    // Assignment of the whole field keeps the old time level
    voidFraction_.primitiveFieldRef() = eps;
    voidFraction_.correctBoundaryConditions();
    epsP_.correctBoundaryConditions();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidPhase::solidPhase(const fvMesh& mesh)
:
    mesh_(mesh),
    dict_(dictIO(mesh)),
    hasStatic_(false),
    epsMin_(0.1),
    staticMin_(0.01),
    faceModel_(),
    solidFraction_
    (
        optionalField(mesh, "solidFraction"),
        mesh,
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    particleFraction_
    (
        derivedField(mesh, "particleFraction", false),
        mesh,
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    voidFraction_
    (
        derivedField(mesh, "voidFraction", false),
        mesh,
        dimensionedScalar("one", dimless, 1.0),
        zeroGradientFvPatchScalarField::typeName
    ),
    epsP_
    (
        derivedField(mesh, "epsP", false),
        mesh,
        dimensionedScalar("one", dimless, 1.0),
        zeroGradientFvPatchScalarField::typeName
    ),
    particles_(),
    Ksl_
    (
        derivedField(mesh, "Ksl", false),
        mesh,
        dimensionedScalar(dimDensity/dimTime, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    KslUp_
    (
        derivedField(mesh, "KslUp", false),
        mesh,
        dimensionedVector(dimDensity*dimVelocity/dimTime, Zero),
        zeroGradientFvPatchVectorField::typeName
    ),
    Fp_
    (
        derivedField(mesh, "Fp", false),
        mesh,
        dimensionedVector(dimDensity*dimVelocity/dimTime, Zero),
        zeroGradientFvPatchVectorField::typeName
    ),
    nFloored_(0)
{
    demVof::checkKeywords
    (
        dict_,
        wordList
        ({
            "particles", "faceVoidFraction", "voidFraction", "drag",
            "frozenBed", "DEM", "forces"
        })
    );

    // The file header's FoamFile entry is not part of the dictionary
    const word particlesType
    (
        dict_.lookupOrDefault<word>("particles", "none")
    );

    const dictionary& voidDict = dict_.subOrEmptyDict("voidFraction");
    if (particlesType != "DEM")
    {
        demVof::checkKeywords(voidDict, wordList({"minimum", "staticMinimum"}));
    }
    epsMin_ = demVof::readBounded(voidDict, "minimum", 0.1, 0, 1);
    staticMin_ = demVof::readBounded(voidDict, "staticMinimum", 0.01, 0, 1);

    faceModel_ = faceVoidFraction::New
    (
        dict_.subOrEmptyDict("faceVoidFraction"),
        mesh_
    );

    // Static solid
    hasStatic_ = (solidFraction_.readOpt() == IOobject::READ_IF_PRESENT);

    if (hasStatic_)
    {
        const scalar soMin = gMin(solidFraction_.primitiveField());
        const scalar soMax = gMax(solidFraction_.primitiveField());

        if (soMin < 0 || soMax > 1 - staticMin_)
        {
            label nBad = 0;
            forAll(solidFraction_, celli)
            {
                const scalar so = solidFraction_[celli];
                if (so < 0 || so > 1 - staticMin_)
                {
                    ++nBad;
                }
            }
            reduce(nBad, sumOp<label>());

            FatalErrorInFunction
                << "Field " << solidFraction_.objectPath() << ": " << nBad
                << " cells have a static solid fraction outside [0, "
                << 1 - staticMin_ << "] (found [" << soMin << ", " << soMax
                << "])." << nl
                << "    A cell must keep an open fraction of at least"
                << " voidFraction.staticMinimum = " << staticMin_ << "." << nl
                << "    Remove fully solid cells from the mesh: run"
                << " setSolidFraction (it writes the cellSet fluidCells)"
                << " and then 'subsetMesh -overwrite fluidCells -patch"
                << " <wallPatch>'." << exit(FatalError);
        }

        Info<< "Static solid fraction in [" << soMin << ", " << soMax
            << "], solid volume "
            << gSum(solidFraction_.primitiveField()*mesh_.V().field())
            << " m^3" << endl;
    }

    // Moving solid
    particles_ = particleCoupling::New(particlesType, mesh_, dict_);

    if (particles_->active())
    {
        particleFraction_.writeOpt() = IOobject::AUTO_WRITE;
        Fp_.writeOpt() = IOobject::AUTO_WRITE;
        particles_->advance(particleFraction_);
    }

    if (active())
    {
        voidFraction_.writeOpt() = IOobject::AUTO_WRITE;
    }

    updateVoidFraction();

    if (changing())
    {
        // Keep the previous time level of eps for ddt(eps)
        voidFraction_.oldTime();
    }

    Info<< "Void fraction: " << (active() ? "solids present" : "no solids")
        << ", min(eps) " << gMin(voidFraction_.primitiveField())
        << ", floor of eps_p " << epsMin_ << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::solidPhase::advance()
{
    if (changing())
    {
        // Touch the field first so that its old time level is stored
        voidFraction_.storeOldTimes();
        particles_->advance(particleFraction_);
        updateVoidFraction();
    }
}


Foam::tmp<Foam::surfaceScalarField> Foam::solidPhase::facePorosity
(
    const surfaceScalarField& phi
) const
{
    return faceModel_->interpolate(voidFraction_, phi);
}


Foam::tmp<Foam::surfaceScalarField> Foam::solidPhase::forcePorosity() const
{
    return linearInterpolate(voidFraction_);
}


void Foam::solidPhase::setExchange(const fluidState& fluid)
{
    if (exchange())
    {
        particles_->setExchange(fluid, epsP_, Ksl_, KslUp_);
    }
}


void Foam::solidPhase::afterFluidSolve(const fluidState& fluid)
{
    if (exchange())
    {
        Fp_ = KslUp_ - Ksl_*fluid.U;
        particles_->afterFluidSolve(fluid, epsP_, Ksl_, KslUp_);
    }
}


// ************************************************************************* //
