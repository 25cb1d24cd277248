{
    const scalarField& a = alpha1.primitiveField();
    const scalarField& V = mesh.V().field();
    const scalarField magSqrU(magSqr(U.primitiveField()));

    // A non-finite velocity or pressure stops the run before anything of
    // this step is written: the last written time stays good on disk
    forAll(magSqrU, celli)
    {
        if (!std::isfinite(magSqrU[celli]) || !std::isfinite(p[celli]))
        {
            FatalErrorInFunction
                << "Non-finite " << (std::isfinite(magSqrU[celli]) ? "p" : "U")
                << " at time " << runTime.timeName() << " in cell " << celli
                << " at " << mesh.C()[celli]
                << ": stopping without writing this time."
                << " Reduce maxCo/maxDeltaT or check the case." << nl
                << exit(FatalError);
        }
    }

    const scalar volume = gSum(a*V);
    const scalar kineticEnergy = 0.5*rho1.value()*gSum(a*magSqrU*V);

    scalar maxMagU = 0;
    forAll(a, celli)
    {
        if (a[celli] >= 0.5)
        {
            maxMagU = max(maxMagU, magSqrU[celli]);
        }
    }
    maxMagU = Foam::sqrt(returnReduce(maxMagU, maxOp<scalar>()));

    const granularRheology::statistics& st = rheology.stats();

    Info<< "Granular phase: volume = " << volume
        << " (relative change " << (volume - granularVolume0)/max(granularVolume0, VSMALL)
        << "), kinetic energy = " << kineticEnergy
        << ", max |U| = " << maxMagU << nl
        << "    yielded " << st.yieldedFraction
        << ", capped " << st.capFraction
        << ", at pMin " << st.pMinFraction
        << ", max I " << st.maxI << endl;

    if (granularDiagnosticsFile.valid())
    {
        granularDiagnosticsFile()
            << runTime.value() << tab << volume << tab << kineticEnergy
            << tab << maxMagU << tab << st.yieldedFraction
            << tab << st.capFraction << tab << st.pMinFraction
            << tab << st.maxI << tab << runTime.deltaTValue() << endl;
    }
}

if (openPatches.size())
{
    scalarField fluxes(openPatches.size(), Zero);
    forAll(openPatches, i)
    {
        fluxes[i] = gSum(alphaPhi10.boundaryField()[openPatches[i]]);
    }

    if (patchFluxesFile.valid())
    {
        patchFluxesFile() << runTime.value();
        for (const scalar flux : fluxes)
        {
            patchFluxesFile() << tab << flux;
        }
        patchFluxesFile() << endl;
    }
}

// Every step, for time averages (fieldAverage) as well as the written fields
{
    forAll(wallShearStress.boundaryField(), patchi)
    {
        if (isA<wallFvPatch>(mesh.boundary()[patchi]))
        {
            const vectorField n(mesh.boundary()[patchi].nf());
            const vectorField tau
            (
                -mu.boundaryField()[patchi]*U.boundaryField()[patchi].snGrad()
            );
            wallShearStress.boundaryFieldRef()[patchi] = tau - n*(n & tau);
        }
    }
}
