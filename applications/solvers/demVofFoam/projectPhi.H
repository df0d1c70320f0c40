// Project the flux phi so that d(eps)/dt + div(phi) = 0 (dEpsdt given):
//
//     phi -= eps_f grad(Phi) . S_f,  laplacian(eps_f, Phi) = d(eps)/dt + div(phi)
//
// Phi is zero on the patches where p_rgh is fixed (fluid leaves or enters
// there) and has zero gradient elsewhere; p_rghFinal's solver settings.
{
    wordList PhiTypes
    (
        p_rgh.boundaryField().size(),
        zeroGradientFvPatchScalarField::typeName
    );

    forAll(p_rgh.boundaryField(), patchi)
    {
        if (p_rgh.boundaryField()[patchi].fixesValue())
        {
            PhiTypes[patchi] = fixedValueFvPatchScalarField::typeName;
        }
    }

    volScalarField PhiEps
    (
        IOobject
        (
            "PhiEps",
            runTime.timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh,
        dimensionedScalar(dimArea/dimTime, Zero),
        PhiTypes
    );

    for (label nonOrth = 0; nonOrth <= pimple.nNonOrthCorr(); ++nonOrth)
    {
        fvScalarMatrix PhiEqn
        (
            fvm::laplacian(epsf, PhiEps, "laplacian(rAUf,p_rgh)")
         == fvc::div(phi)
        );
        PhiEqn -= dEpsdt;

        PhiEqn.setReference(pRefCell, 0);
        PhiEqn.solve(mesh.solver(p_rgh.select(true)));

        if (nonOrth == pimple.nNonOrthCorr())
        {
            phi -= PhiEqn.flux();
        }
    }
}
