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

#include "faceVoidFraction.H"

// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

template<class CombineOp>
Foam::tmp<Foam::surfaceScalarField> Foam::faceVoidFraction::combine
(
    const volScalarField& eps,
    const surfaceScalarField& phi,
    const CombineOp& cop
) const
{
    tmp<surfaceScalarField> tepsf
    (
        new surfaceScalarField
        (
            IOobject
            (
                "faceVoidFraction",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            dimensionedScalar(dimless, Zero)
        )
    );
    surfaceScalarField& epsf = tepsf.ref();

    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const scalarField& epsi = eps.primitiveField();
    const scalarField& phii = phi.primitiveField();
    scalarField& epsfi = epsf.primitiveFieldRef();

    forAll(own, facei)
    {
        epsfi[facei] =
            cop(epsi[own[facei]], epsi[nei[facei]], phii[facei]);
    }

    surfaceScalarField::Boundary& epsfb = epsf.boundaryFieldRef();

    forAll(epsfb, patchi)
    {
        const fvPatchScalarField& epsp = eps.boundaryField()[patchi];
        fvsPatchScalarField& epsfp = epsfb[patchi];

        if (epsp.coupled())
        {
            const scalarField epsOwn(epsp.patchInternalField());
            const scalarField epsNei(epsp.patchNeighbourField());
            const scalarField& phip = phi.boundaryField()[patchi];

            forAll(epsfp, i)
            {
                epsfp[i] = cop(epsOwn[i], epsNei[i], phip[i]);
            }
        }
        else
        {
            epsfp = epsp;
        }
    }

    return tepsf;
}


// ************************************************************************* //
