// The liquid-fraction equation and the continuity equation share the Euler
// ddt(eps alpha) and ddt(eps): other ddt schemes for alpha are refused
{
    tmp<fv::ddtScheme<scalar>> tddtAlpha
    (
        fv::ddtScheme<scalar>::New(mesh, mesh.ddtScheme("ddt(alpha)"))
    );

    if (!isType<fv::EulerDdtScheme<scalar>>(tddtAlpha()))
    {
        FatalErrorInFunction
            << "demVofFoam solves the liquid fraction with the Euler scheme;"
            << " the ddtSchemes entry for ddt(alpha) in "
            << static_cast<const fvSchemes&>(mesh).objectPath() << " selects '"
            << tddtAlpha().type() << "'." << nl
            << "    Allowed: Euler (or a 'default Euler' entry)"
            << exit(FatalError);
    }
}
