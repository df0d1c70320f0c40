// Continuity error of the porous mixture: d(eps)/dt + div(phi)
{
    volScalarField::Internal contErr(fvc::div(phi)()());

    if (solids.changing())
    {
        contErr += dEpsdt;
    }

    const scalar sumLocalContErr =
        runTime.deltaTValue()
       *mag(contErr)().weightedAverage(mesh.V()).value();

    const scalar globalContErr =
        runTime.deltaTValue()*contErr.weightedAverage(mesh.V()).value();

    cumulativeContErr += globalContErr;

    Info<< "time step continuity errors : sum local = " << sumLocalContErr
        << ", global = " << globalContErr
        << ", cumulative = " << cumulativeContErr
        << endl;
}
