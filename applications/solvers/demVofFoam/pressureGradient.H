// Total pressure gradient as the momentum equation sees it:
// grad(p) = grad(p_rgh) + gh grad(rho) + rho g, reconstructed from the same
// face gradients, so that a grain in still water feels exactly its
// buoyancy
gradp =
    demVof::reconstruct
    (
        (fvc::snGrad(p_rgh) + ghf*fvc::snGrad(rho))*mesh.magSf()
    )
  + rho*g;
