// The solver settings of the void-fraction projection (projectPhi.H):
// PhiEpsControls, the solvers entry PhiEps of system/fvSolution, else
// p_rghFinal's.  PhiEps is solved from zero, so a relTol would stop at a
// fraction of the first residual whatever the step: the entry used must have
// relTol 0 and say how far in its tolerance.  Checked before the first step
// when the void fraction moves (an interFoam case, whose p_rghFinal may have
// a relTol, is not concerned) and on every use (fvSolution may be edited
// during a run).

const dictionary& solvers = mesh.solutionDict().subDict("solvers");
const auto PhiEpsEntry = solvers.csearch(PhiEps.name());
const keyType controlsName
(
    PhiEpsEntry.good()
  ? PhiEpsEntry.ref().keyword()
  : keyType(p_rgh.select(true))
);
const dictionary& PhiEpsControls =
    mesh.solverDict(PhiEpsEntry.good() ? PhiEps.name() : controlsName);

if (PhiEpsControls.lookupOrDefault<scalar>("relTol", 0) != 0)
{
    FatalIOErrorInFunction(PhiEpsControls)
        << "The void-fraction projection (" << PhiEps.name()
        << ") uses the solvers entry " << controlsName
        << " of system/fvSolution, whose relTol is "
        << PhiEpsControls.get<scalar>("relTol") << "." << nl
        << "    Allowed: relTol 0 (" << PhiEps.name()
        << " is solved from zero each step; set its tolerance)."
        << " An entry of its own, e.g." << nl
        << "        " << PhiEps.name()
        << " { $p_rghFinal; tolerance 1e-6; }" << nl
        << "    takes precedence over a pattern such as"
        << " \"(p_rgh|PhiEps)\"."
        << exit(FatalIOError);
}
