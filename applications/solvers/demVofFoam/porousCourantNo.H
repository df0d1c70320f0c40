// Courant numbers on the open volume eps*V of each cell (the volume the
// fluid flux fills); with eps = 1 those of interFoam
scalar CoNum = 0.0;
scalar meanCoNum = 0.0;
scalar alphaCoNum = 0.0;
scalar meanAlphaCoNum = 0.0;

if (mesh.nInternalFaces())
{
    const scalarField epsV(eps.primitiveField()*mesh.V().field());
    const scalarField sumPhi
    (
        fvc::surfaceSum(mag(phi))().primitiveField()
    );

    CoNum = 0.5*gMax(sumPhi/epsV)*runTime.deltaTValue();
    meanCoNum = 0.5*(gSum(sumPhi)/gSum(epsV))*runTime.deltaTValue();

    const scalarField sumPhiAlpha
    (
        mixture.nearInterface()().primitiveField()*sumPhi
    );

    alphaCoNum = 0.5*gMax(sumPhiAlpha/epsV)*runTime.deltaTValue();
    meanAlphaCoNum =
        0.5*(gSum(sumPhiAlpha)/gSum(epsV))*runTime.deltaTValue();
}

Info<< "Courant Number mean: " << meanCoNum
    << " max: " << CoNum << endl;
Info<< "Interface Courant Number mean: " << meanAlphaCoNum
    << " max: " << alphaCoNum << endl;
