{
    if (correctPhi)
    {
        rAU.ref() = 1.0/UEqn.A();
    }
    else
    {
        rAU = 1.0/UEqn.A();
    }

    surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU()));
    volVectorField HbyA(constrainHbyA(rAU()*UEqn.H(), U, p_rgh));

    // The consistent (PISO-C) correction: in a bed far more viscous than rho dx^2/dt, the plain
    // correction (1/A) grad(p_rgh) moves a cell without its neighbours, so the correctors sweep
    // the viscous coupling like Jacobi iterations; 1/(A - H1) moves them together.
    tmp<volScalarField> rAtU(rAU());
    if (pimple.consistent())
    {
        rAtU = 1.0/max(1.0/rAU() - UEqn.H1(), 0.5*rho/runTime.deltaT());
    }
    surfaceScalarField rAtUf("rAtUf", fvc::interpolate(rAtU()));
    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA)
      + MRF.zeroFilter
        (
            (ddtCorr ? 1.0 : 0.0)*fvc::interpolate(rho*rAU())*fvc::ddtCorr(U, phi, Uf)
        )
    );
    MRF.makeRelative(phiHbyA);

    if (pimple.consistent())
    {
        // The cell part through fvc::reconstruct, as the velocity correction below: with rAtU far
        // above rAU, a mismatch between two discrete gradients would remain in the steady state.
        const surfaceScalarField snGradp(fvc::snGrad(p_rgh)*mesh.magSf());
        phiHbyA += (rAtUf - rAUf)*snGradp;
        HbyA -= (rAU() - rAtU())*fvc::reconstruct(snGradp);
    }

    if (p_rgh.needReference())
    {
        fvc::makeRelative(phiHbyA, U);
        adjustPhi(phiHbyA, U, p_rgh);
        fvc::makeAbsolute(phiHbyA, U);
    }

    surfaceScalarField phig
    (
        (
            mixture.surfaceTensionForce()
          - ghf*fvc::snGrad(rho)
        )*rAUf*mesh.magSf()
    );

    phiHbyA += phig;

    // Update the pressure BCs to ensure flux consistency
    constrainPressure(p_rgh, U, phiHbyA, rAtUf, MRF);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix p_rghEqn
        (
            fvm::laplacian(rAtUf, p_rgh) == fvc::div(phiHbyA)
        );

        p_rghEqn.setReference(pRefCell, getRefCellValue(p_rgh, pRefCell));

        p_rghEqn.solve(mesh.solver(p_rgh.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - p_rghEqn.flux();

            p_rgh.relax();

            U = HbyA
              + rAU()*fvc::reconstruct(phig/rAUf)
              - rAtU()*fvc::reconstruct(p_rghEqn.flux()/rAtUf);
            U.correctBoundaryConditions();
            fvOptions.correct(U);
        }
    }

    #include "continuityErrs.H"

    // Correct Uf if the mesh is moving
    fvc::correctUf(Uf, U, phi);

    // Make the fluxes relative to the mesh motion
    fvc::makeRelative(phi, U);

    p == p_rgh + rho*gh;

    if (p_rgh.needReference())
    {
        p += dimensionedScalar
        (
            "p",
            p.dimensions(),
            pRefValue - getRefCellValue(p, pRefCell)
        );
        p_rgh = p - rho*gh;
    }

    if (!correctPhi)
    {
        rAU.clear();
    }
}
