// Time history of the granular phase: postProcessing/granularDiagnostics/
// <startTime>/granularDiagnostics.dat, one line per time step (master only)
autoPtr<OFstream> granularDiagnosticsFile
(
    seriesFile::New(runTime, "granularDiagnostics", "granularDiagnostics.dat")
);

if (Pstream::master())
{
    granularDiagnosticsFile().precision(12);
    granularDiagnosticsFile()
        << "# Granular phase " << alpha1.name()
        << ": volume [m3], kinetic energy [J], max |U| [m/s] of cells with"
        << " alpha >= 0.5, fractions of them yielded, capped at etaMax,"
        << " floored at pMin; max I" << nl
        << "# Time\tvolume\tkineticEnergy\tmaxMagU\tyieldedFraction"
        << "\tcapFraction\tpMinFraction\tmaxI\tdeltaT" << endl;
}

const scalar granularVolume0 =
    gSum(alpha1.primitiveField()*mesh.V().field());

// Granular volume flux through each open patch (not wall, coupled, empty or
// symmetry), positive out of the domain, from the MULES flux alphaPhi of the
// step: postProcessing/granularDiagnostics/<startTime>/patchFluxes.dat.
// An inflow-outflow case is steady when the fluxes balance.
labelList openPatches;
forAll(mesh.boundaryMesh(), patchi)
{
    const polyPatch& pp = mesh.boundaryMesh()[patchi];
    if
    (
        !pp.coupled()
     && !isA<wallPolyPatch>(pp)
     && !isA<emptyPolyPatch>(pp)
     && !isA<symmetryPolyPatch>(pp)
     && !isA<symmetryPlanePolyPatch>(pp)
     && !isA<wedgePolyPatch>(pp)
    )
    {
        openPatches.append(patchi);
    }
}

autoPtr<OFstream> patchFluxesFile;

if (Pstream::master() && openPatches.size())
{
    patchFluxesFile =
        seriesFile::New(runTime, "granularDiagnostics", "patchFluxes.dat");
    patchFluxesFile().precision(12);
    patchFluxesFile()
        << "# Granular volume flux [m3/s] of " << alpha1.name()
        << " out through each open patch (negative: in)" << nl
        << "# Time";
    for (const label patchi : openPatches)
    {
        patchFluxesFile() << tab << mesh.boundaryMesh()[patchi].name();
    }
    patchFluxesFile() << endl;
}

// Shear stress the mixture exerts on each wall, tau_w = -mu_b snGrad(U)
// tangential [Pa], with mu_b the viscosity of the solver's own wall flux
// (the registered mu): updated every step (fieldAverage can average it) and
// written with the fields, for the basal and wall friction of chute flows (OpenFOAM's wallShearStress function object needs
// a turbulence model and would use another viscosity)
volVectorField wallShearStress
(
    IOobject
    (
        "wallShearStress",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedVector("wallShearStress", dimPressure, Zero)
);
