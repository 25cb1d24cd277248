{
    const volScalarField rAU("rAU", 1.0/UEqn.A());
    const surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU));

    // SIMPLEC ("consistent yes" in PIMPLE): the pressure correction sees
    // 1/(A - H1), the inertia left once the neighbour coefficients are
    // taken out. Where the granular viscosity dominates A this is rho/dt,
    // and the corrector no longer neglects the (large) viscous coupling of
    // neighbouring velocities, which makes the plain PISO corrector unstable
    // once nu dt/dx^2 >> 1.
    const volScalarField rAtU
    (
        "rAtU",
        pimple.consistent()
      ? tmp<volScalarField>(1.0/max(1.0/rAU - UEqn.H1(), 0.1/rAU))
      : tmp<volScalarField>(rAU)
    );
    const surfaceScalarField rAtUf("rAtUf", fvc::interpolate(rAtU));

    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p_rgh));

    // All face forces (forcesf of UEqn.H) with the pressure of the previous
    // corrector: the part that SIMPLEC keeps with rAU
    const surfaceScalarField forcesOldf
    (
        forcesf - fvc::snGrad(p_rgh)*mesh.magSf()
    );

    const surfaceScalarField phig("phig", rAtUf*forcesf);

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA)
      + fvc::interpolate(rho*rAU)*fvc::ddtCorr(U, phi)
      + phig
    );

    if (pimple.consistent())
    {
        phiHbyA += (rAUf - rAtUf)*forcesOldf;
    }

    if (p_rgh.needReference())
    {
        adjustPhi(phiHbyA, U, p_rgh);
    }

    // Pressure boundary conditions consistent with the flux
    constrainPressure(p_rgh, U, phiHbyA, rAtUf);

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

            U = HbyA + rAtU*fvc::reconstruct((phig - p_rghEqn.flux())/rAtUf);
            if (pimple.consistent())
            {
                U += (rAU - rAtU)*fvc::reconstruct(forcesOldf);
            }
            U.correctBoundaryConditions();
            fvOptions.correct(U);
        }
    }

    #include "continuityErrs.H"

    p == p_rgh + rho*gh;

    #include "setPressureReference.H"
}
