// Momentum of the mixture. Viscous stress div(mu (grad U + grad U^T)):
// Laplacian with stressImplicitFactor*mu implicit, the excess explicit
// (see the solver's Description), transpose part explicit.
const surfaceScalarField muf
(
    "muf",
    harmonicViscosity
  ? 1.0/fvc::interpolate(1.0/mixture.mu())
  : fvc::interpolate(mixture.mu())
);

const volTensorField gradU(fvc::grad(U));

fvVectorMatrix UEqn
(
    fvm::ddt(rho, U) + fvm::div(rhoPhi, U)
  - fvm::laplacian(stressImplicitFactor*muf, U)
  + fvc::laplacian((stressImplicitFactor - 1)*muf, U)
  - fvc::div(muf*(mesh.Sf() & fvc::interpolate(dev2(T(gradU)))))
 ==
    fvOptions(rho, U)
);

UEqn.relax();

fvOptions.constrain(UEqn);

// Face forces per unit area: surface tension, hydrostatic density gradient,
// slope driving of the excess weight, pressure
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
