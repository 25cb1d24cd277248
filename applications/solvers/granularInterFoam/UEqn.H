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
              + slopeForcef
              - fvc::snGrad(p_rgh)
            )*mesh.magSf()
        )
    );

    fvOptions.correct(U);
}
