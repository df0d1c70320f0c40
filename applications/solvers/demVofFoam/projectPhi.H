// Project the flux phi so that d(eps)/dt + div(phi) = 0 (dEpsdt given):
//
//     phi -= eps_f grad(Phi) . S_f,
//     laplacian(eps_f, Phi) = d(eps)/dt + div(phi)
//
// Phi (PhiEps, solved from zero each time, so that a restarted run repeats
// the continuous one) is zero on the patches where p_rgh is fixed (fluid
// leaves or enters there) and has zero gradient elsewhere; its solver
// settings: projectionControls.H.
{
    #include "projectionControls.H"

    PhiEps == dimensionedScalar(PhiEps.dimensions(), Zero);

    for (label nonOrth = 0; nonOrth <= pimple.nNonOrthCorr(); ++nonOrth)
    {
        fvScalarMatrix PhiEqn
        (
            fvm::laplacian(epsf, PhiEps, "laplacian(rAUf,p_rgh)")
         == fvc::div(phi)
        );
        PhiEqn -= dEpsdt;

        PhiEqn.setReference(pRefCell, 0);
        PhiEqn.solve(PhiEpsControls);

        if (nonOrth == pimple.nNonOrthCorr())
        {
            phi -= PhiEqn.flux();
        }
    }
}
