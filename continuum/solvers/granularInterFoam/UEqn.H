    // interFoam v1912's momentum predictor, with the viscous stress of a granular phase whose
    // model evaluates its viscosity at faces (viscosityStencil face registers nuf.<phase>): the
    // mixture's face viscosity then enters both parts of the stress, as interFoam's laminar
    // stress would with the cell viscosity interpolated.
    MRF.correctBoundaryVelocity(U);

    const word granularNufName("nuf." + mixture.phase1Name());
    tmp<fvVectorMatrix> tviscousStress;
    if (mesh.foundObject<surfaceScalarField>(granularNufName))
    {
        const surfaceScalarField& nu1f = mesh.lookupObject<surfaceScalarField>(granularNufName);
        const surfaceScalarField alpha1f(min(max(fvc::interpolate(alpha1), scalar(0)), scalar(1)));
        const surfaceScalarField muf
        (
            alpha1f*mixture.rho1()*nu1f
          + (scalar(1) - alpha1f)*mixture.rho2()*fvc::interpolate(mixture.nuModel2().nu())
        );
        tviscousStress =
          - fvm::laplacian(muf, U)
          - fvc::div(muf*(mesh.Sf() & fvc::interpolate(dev2(T(fvc::grad(U))))));
    }
    else
    {
        tviscousStress = turbulence->divDevRhoReff(rho, U);
    }

    fvVectorMatrix UEqn
    (
        fvm::ddt(rho, U) + fvm::div(rhoPhi, U)
      + MRF.DDt(rho, U)
      + tviscousStress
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
