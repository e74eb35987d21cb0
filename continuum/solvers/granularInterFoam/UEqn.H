    // The momentum equation of interFoam, with the viscous stress
    //     div(muEff (grad(U) + grad(U)^T))
    // stabilised by both-sides diffusion. interFoam takes the transpose part explicitly: where
    // the viscosity jumps by orders of magnitude (a capped bed beside its flowing layer), the
    // strain-rate modes of a cell are then not damped once (jump of nu) dt/dx^2 exceeds about
    // one; they flip sign from step to step. The Laplacian of bothSidesDiffusion*muEff, implicit
    // on the left and of the current U on the right, damps them for any dt; the two terms cancel
    // once U stops changing, so a steady state is interFoam's (docs/continuum.md).
    MRF.correctBoundaryVelocity(U);

    const scalar bothSidesDiffusion
    (
        pimple.dict().lookupOrDefault<scalar>("bothSidesDiffusion", 1)
    );
    if (bothSidesDiffusion < 0)
    {
        FatalIOErrorInFunction(pimple.dict())
            << "bothSidesDiffusion " << bothSidesDiffusion << " must be >= 0"
            << " (0: interFoam's explicit transpose part)" << exit(FatalIOError);
    }
    // Named as interFoam's term names it, so that an interFoam case's fvSchemes serve unchanged.
    const volScalarField muEff("(rho*nuEff)", rho*turbulence->nuEff());

    fvVectorMatrix UEqn
    (
        fvm::ddt(rho, U) + fvm::div(rhoPhi, U)
      + MRF.DDt(rho, U)
      - fvc::div(muEff*dev2(T(fvc::grad(U))))
      - fvm::laplacian((1 + bothSidesDiffusion)*muEff, U)
      + fvc::laplacian(bothSidesDiffusion*muEff, U)
     ==
        fvOptions(rho, U)
    );

    UEqn.relax();

    fvOptions.constrain(UEqn);

    if (pimple.momentumPredictor())
    {
        solve
        (
            UEqn
         ==
            fvc::reconstruct
            (
                (
                    mixture.surfaceTensionForce()
                  - ghf*fvc::snGrad(rho)
                  - fvc::snGrad(p_rgh)
                ) * mesh.magSf()
            )
        );

        fvOptions.correct(U);
    }
