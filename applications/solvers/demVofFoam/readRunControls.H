// Controls of controlDict that OpenFOAM's readTimeControls.H does not read
const scalar maxAlphaCo
(
    runTime.controlDict().lookupOrDefault<scalar>("maxAlphaCo", 1)
);

// A larger velocity (or a non-finite one) stops the run: checkDivergence.H
const scalar maxVelocity
(
    runTime.controlDict().lookupOrDefault<scalar>("maxVelocity", 1e3)
);
