// Run controls of the time loop (demVof::runControl): stop signals and the
// floating point exception message, a fixed deltaT edited during the run,
// maxVelocity, the liquid report, writes that are complete or recognisably
// incomplete, memory use
demVof::runControl runControl(runTime, eps, alpha1);
const scalar maxAlphaCo(runControl.maxAlphaCo());
