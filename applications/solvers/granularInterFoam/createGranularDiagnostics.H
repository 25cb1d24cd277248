// Time history of the granular phase: postProcessing/granularDiagnostics/
// <startTime>/granularDiagnostics.dat, one line per time step (master only)
autoPtr<OFstream> granularDiagnosticsFile;

if (Pstream::master())
{
    const fileName dir
    (
        runTime.rootPath()/runTime.globalCaseName()
       /"postProcessing"/"granularDiagnostics"/runTime.timeName()
    );
    mkDir(dir);
    granularDiagnosticsFile.reset(new OFstream(dir/"granularDiagnostics.dat"));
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
