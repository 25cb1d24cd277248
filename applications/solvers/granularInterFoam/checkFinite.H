// A non-finite velocity or pressure stops the run before anything of this
// step is written: the last written time stays good on disk
{
    const vectorField& Uc = U.primitiveField();
    forAll(Uc, celli)
    {
        const scalar magSqrU = magSqr(Uc[celli]);
        if (!std::isfinite(magSqrU) || !std::isfinite(p[celli]))
        {
            FatalErrorInFunction
                << "Non-finite " << (std::isfinite(magSqrU) ? "p" : "U")
                << " at time " << runTime.timeName() << " in cell " << celli
                << " at " << mesh.C()[celli]
                << ": stopping without writing this time."
                << " Reduce maxCo/maxDeltaT or check the case." << nl
                << exit(FatalError);
        }
    }
}
