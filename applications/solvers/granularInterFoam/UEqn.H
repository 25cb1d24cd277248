// Momentum of the mixture. Viscous stress div(mu (grad U + grad U^T)):
// Laplacian with stressImplicitFactor*mu implicit, the excess explicit
// (see the solver's Description), transpose part explicit.
mu = mixture.mu();

surfaceScalarField muf
(
    "muf",
    [&]() -> tmp<surfaceScalarField>
    {
        if (viscosityInterpolation == viscosityInterpolationType::face)
        {
            // The granular law on the faces, blended with the ambient
            // fluid's viscosity by the face phase fraction
            const surfaceScalarField muAmbientf
            (
                rho2*fvc::interpolate(mixture.nuModel2().nu())
            );
            return
                fvc::interpolate(min(max(alpha1, scalar(0)), scalar(1)))
               *(rheology.etaFace() - muAmbientf)
              + muAmbientf;
        }
        if (viscosityInterpolation == viscosityInterpolationType::harmonic)
        {
            return 1.0/fvc::interpolate(1.0/mu);
        }
        return fvc::interpolate(mu);
    }()
);

// Walls that set their stress from the wall cells (cellViscosityWall: the
// Coulomb wall) take the wall cells' viscosity
rheology.correctWallViscosity(mu, muf);

// Wall conditions (coulombWallFriction) see the viscosity of the wall flux.
// Not the coupled patches: there mu holds the neighbour cells' viscosity, which
// the transpose term's interpolation of mu dev2(T(grad U)) needs
forAll(mu.boundaryField(), patchi)
{
    if (!mu.boundaryField()[patchi].coupled())
    {
        mu.boundaryFieldRef()[patchi] == muf.boundaryField()[patchi];
    }
}

fvVectorMatrix UEqn
(
    fvm::ddt(rho, U) + fvm::div(rhoPhi, U)
  - (
        stressImplicitFactor == 1
      ? fvm::laplacian(muf, U)
      : fvm::laplacian(stressImplicitFactor*muf, U)
    )
);

if (stressImplicitFactor != 1)
{
    // The implicit excess over the true viscosity, taken back explicitly.
    // Skipped at the default factor 1, where it is zero but cost a Laplacian
    // of U with its non-orthogonal correction (benchmarks/results/profile.md)
    UEqn += fvc::laplacian((stressImplicitFactor - 1)*muf, U);
}

UEqn -= fvc::div
(
    mu*dev2(T(rheology.gradU())),   // grad(U) of this corrector
    "div(((rho*nuEff)*dev2(T(grad(U)))))"     // interFoam's scheme name
);

UEqn -= fvOptions(rho, U);

UEqn.relax();

fvOptions.constrain(UEqn);

// Slope driving of the excess weight over the ambient fluid, as a face force
// per unit area (zero without slopeDriving)
const surfaceScalarField slopeForcef
(
    "slopeForcef",
    fvc::interpolate(rho - rho2)*(gSlope & mesh.Sf())/mesh.magSf()
);

// Face forces other than the pressure (surface tension, hydrostatic density
// gradient, slope driving), times the face area: fixed for this outer
// corrector, shared by the predictor and every pressure corrector
const surfaceScalarField forcesf
(
    "forcesf",
    (
        mixture.surfaceTensionForce()
      - ghf*fvc::snGrad(rho)
      + slopeForcef
    )*mesh.magSf()
);

if (pimple.momentumPredictor())
{
    tmp<fvVectorMatrix> tpredictor
    (
        UEqn
     ==
        reconstruction.reconstruct
        (
            forcesf - fvc::snGrad(p_rgh)*mesh.magSf()
        )
    );

    if (momentumResidual == momentumResidualType::velocity)
    {
        // Each row by its diagonal: the same solution, but the solver's
        // normalised residual becomes a velocity correction of every cell
        // alike instead of the momentum residual, which the grains' density
        // and viscosity dominate (see granularControls). The pressure
        // correctors keep UEqn's own coefficients.
        tpredictor.ref() *= DimensionedField<scalar, volMesh>
        (
            IOobject
            (
                "momentumRowScale",
                runTime.timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh,
            U.dimensions()/UEqn.dimensions(),
            scalarField(1.0/UEqn.D())
        );
    }

    solve(tpredictor);

    fvOptions.correct(U);
}
