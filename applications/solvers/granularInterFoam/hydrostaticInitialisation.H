// Hydrostatic start: when p_rgh is uniform (no pressure was given), solve
// once for the p_rgh that balances the weight of the initial phase
// distribution, so that the grain pressure of the first step is the weight
// of the grains above and not pMin (granularProperties:
// hydrostaticInitialisation, default true). The slope driving is left out:
// it is not balanced by a pressure.
if
(
    controls.hydrostaticInitialisation()
 && gMax(p_rgh.primitiveField()) - gMin(p_rgh.primitiveField())
  <= SMALL*(1 + gMax(mag(p_rgh.primitiveField())))
)
{
    Info<< "Hydrostatic initialisation of p_rgh" << nl << endl;

    const surfaceScalarField rAUf
    (
        IOobject("rAUf", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar("rAUf", dimTime/dimDensity, 1)
    );

    const surfaceScalarField phiHbyA
    (
        "phiHbyA",
        rAUf*(mixture.surfaceTensionForce() - ghf*fvc::snGrad(rho))*mesh.magSf()
    );

    constrainPressure(p_rgh, U, phiHbyA, rAUf);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix p_rghEqn
        (
            fvm::laplacian(rAUf, p_rgh) == fvc::div(phiHbyA)
        );
        p_rghEqn.setReference(pRefCell, getRefCellValue(p_rgh, pRefCell));
        p_rghEqn.solve(mesh.solver(p_rgh.select(true)));
    }

    p == p_rgh + rho*gh;

    #include "setPressureReference.H"

    mixture.correct();
}
