// Momentum of the mixture. Viscous stress div(mu (grad U + grad U^T)):
// Laplacian with stressImplicitFactor*mu implicit, the excess explicit
// (see the solver's Description), transpose part explicit.
const volScalarField mu(mixture.mu());

const surfaceScalarField muf
(
    "muf",
    harmonicViscosity ? 1.0/fvc::interpolate(1.0/mu) : fvc::interpolate(mu)
);

fvVectorMatrix UEqn
(
    fvm::ddt(rho, U) + fvm::div(rhoPhi, U)
  - fvm::laplacian(stressImplicitFactor*muf, U)
  + fvc::laplacian((stressImplicitFactor - 1)*muf, U)
  - fvc::div
    (
        mu*dev2(T(fvc::grad(U))),
        "div(((rho*nuEff)*dev2(T(grad(U)))))"     // interFoam's scheme name
    )
 ==
    fvOptions(rho, U)
);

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
    solve
    (
        UEqn
     ==
        fvc::reconstruct(forcesf - fvc::snGrad(p_rgh)*mesh.magSf())
    );

    fvOptions.correct(U);
}
