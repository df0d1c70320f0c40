// Liquid bookkeeping of the step
{
    const scalar liquidVolume =
        gSum
        (
            eps.primitiveField()*alpha1.primitiveField()*mesh.V().field()
        );

    Info<< "Liquid volume = " << liquidVolume
        << " m^3, relative change since start = "
        << (liquidVolume - liquidVolume0)/max(liquidVolume0, VSMALL)
        << nl
        << "Liquid fraction: Min(" << alpha1.name() << ") = "
        << gMin(alpha1.primitiveField())
        << "  Max(" << alpha1.name() << ") = "
        << gMax(alpha1.primitiveField())
        << "  Min(voidFraction) = " << gMin(eps.primitiveField())
        << endl;

    if (solids.nFloored())
    {
        Info<< "Void fraction: " << solids.nFloored() << " cells cut off at"
            << " the floor (particle volume that could not be spread)"
            << endl;
    }
}
