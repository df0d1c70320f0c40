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
#include "calculatedFvPatchFields.H"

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


Foam::scalar Foam::solidPhase::spreadExcess(scalarField& sp) const
{
    const scalarField& so = solidFraction_.primitiveField();
    const scalarField& V = mesh_.V();
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();

    // The most particle fraction a cell holds with eps_p at the floor
    const scalarField cap((1 - epsMin_)*(1 - so));

    const auto work = [this](const word& name)
    {
        return volScalarField
        (
            IOobject
            (
                "solidPhase:" + name,
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            dimensionedScalar(dimVolume, Zero),
            calculatedFvPatchScalarField::typeName
        );
    };
    volScalarField excess(work("excess"));
    volScalarField room(work("room"));
    volScalarField roomAround(work("roomAround"));

    scalar moved = 0;
    for (label sweep = 0; sweep < maxSpreadSweeps_; ++sweep)
    {
        excess.primitiveFieldRef() = max(sp - cap, scalar(0))*V;

        // The weight of a neighbour: its room, and a little more, so that
        // excess also passes on through full cells (a packed bed) towards
        // cells with room
        room.primitiveFieldRef() = (max(cap - sp, scalar(0)) + 1e-3)*V;

        const scalar total = gSum(excess.primitiveField());
        if (total <= SMALL*gSum(V))
        {
            break;
        }
        moved += total;

        excess.correctBoundaryConditions();
        room.correctBoundaryConditions();

        // The room of each cell's face neighbours, across coupled patches
        // too
        scalarField& around = roomAround.primitiveFieldRef();
        around = 0;
        forAll(own, facei)
        {
            around[own[facei]] += room[nei[facei]];
            around[nei[facei]] += room[own[facei]];
        }
        forAll(mesh_.boundary(), patchi)
        {
            const fvPatchScalarField& rp = room.boundaryField()[patchi];
            if (rp.coupled())
            {
                const scalarField rn(rp.patchNeighbourField());
                const labelUList& fc = rp.patch().faceCells();
                forAll(fc, i)
                {
                    around[fc[i]] += rn[i];
                }
            }
        }
        roomAround.correctBoundaryConditions();

        // Each cell's excess goes to its neighbours in proportion to their
        // room; both sides of a face compute the same transfer, so the
        // particle volume is conserved exactly
        const auto share = [](scalar ex, scalar r, scalar rAround)
        {
            return rAround > VSMALL ? ex*r/rAround : scalar(0);
        };

        scalarField dV(sp.size(), Zero);
        forAll(own, facei)
        {
            const label o = own[facei];
            const label n = nei[facei];
            const scalar t =
                share(excess[o], room[n], around[o])
              - share(excess[n], room[o], around[n]);
            dV[o] -= t;
            dV[n] += t;
        }
        forAll(mesh_.boundary(), patchi)
        {
            const fvPatchScalarField& ep = excess.boundaryField()[patchi];
            if (ep.coupled())
            {
                const scalarField exN(ep.patchNeighbourField());
                const scalarField roomN
                (
                    room.boundaryField()[patchi].patchNeighbourField()
                );
                const scalarField aroundN
                (
                    roomAround.boundaryField()[patchi].patchNeighbourField()
                );
                const labelUList& fc = ep.patch().faceCells();
                forAll(fc, i)
                {
                    const label c = fc[i];
                    dV[c] +=
                        share(exN[i], room[c], aroundN[i])
                      - share(excess[c], roomN[i], around[c]);
                }
            }
        }

        sp += dV/V;
    }

    return moved;
}


void Foam::solidPhase::updateVoidFraction()
{
    const scalarField& so = solidFraction_.primitiveField();

    // The particles' solid as the fluid sees it: what a cell cannot hold
    // at the floor of eps_p spread to its neighbours
    scalarField sp(particleFraction_.primitiveField());
    spreadExcess(sp);

    scalarField& epsPi = epsP_.primitiveFieldRef();
    scalarField eps(mesh_.nCells());

    label nFloored = 0;

    forAll(eps, celli)
    {
        const scalar open = 1 - so[celli];
        scalar epsp = 1 - sp[celli]/open;

        // What could not be spread (after maxSpreadSweeps_) is cut off
        if (epsp < epsMin_*(1 - 1e-9))
        {
            ++nFloored;
        }
        epsp = max(epsp, epsMin_);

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

    const dictionary& voidDict = demVof::modelDict(dict_, "voidFraction");
    // The models of particles from the DEM have more keywords (they
    // check them); an unknown particles type is reported by its selection
    if (particlesType == "none" || particlesType == "frozenBed")
    {
        demVof::checkKeywords(voidDict, wordList({"minimum", "staticMinimum"}));
    }
    epsMin_ = demVof::readBounded(voidDict, "minimum", 0.1, 0, 1);
    staticMin_ = demVof::readBounded(voidDict, "staticMinimum", 0.01, 0, 1);

    faceModel_ = faceVoidFraction::New
    (
        demVof::modelDict(dict_, "faceVoidFraction"),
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
