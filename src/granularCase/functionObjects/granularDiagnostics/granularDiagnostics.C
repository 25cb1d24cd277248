/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "granularDiagnostics.H"
#include "granularRheology.H"
#include "granularInput.H"
#include "seriesFile.H"
#include "incompressibleTwoPhaseMixture.H"
#include "surfaceFields.H"
#include "wallFvPatch.H"
#include "wallPolyPatch.H"
#include "emptyPolyPatch.H"
#include "symmetryPolyPatch.H"
#include "symmetryPlanePolyPatch.H"
#include "wedgePolyPatch.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(granularDiagnostics, 0);
    addToRunTimeSelectionTable(functionObject, granularDiagnostics, dictionary);
}
}


const Foam::scalar
Foam::functionObjects::granularDiagnostics::illPosedWarning = 0.01;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::labelList
Foam::functionObjects::granularDiagnostics::openPatches() const
{
    DynamicList<label> open;
    forAll(mesh_.boundaryMesh(), patchi)
    {
        const polyPatch& pp = mesh_.boundaryMesh()[patchi];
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
            open.append(patchi);
        }
    }
    return labelList(std::move(open));
}


void Foam::functionObjects::granularDiagnostics::openFiles()
{
    const Time& runTime = time_;

    diagnosticsFile_ =
        seriesFile::New(runTime, name(), "granularDiagnostics.dat");
    if (Pstream::master())
    {
        diagnosticsFile_().precision(12);
        diagnosticsFile_()
            << "# Granular phase " << alphaName_
            << ": volume [m3], kinetic energy [J], max |U| [m/s] of cells"
            << " with alpha >= 0.5, fractions of them yielded, capped at"
            << " etaMax, floored at pMin; max I; time step [s]; fractions"
            << " of them not capped and below, and above, the well-posed"
            << " range ";
        granularRheology::writeRange(diagnosticsFile_(), wellPosed_)
            << " (all above where it is empty)" << nl
            << "# Time\tvolume\tkineticEnergy\tmaxMagU\tyieldedFraction"
            << "\tcapFraction\tpMinFraction\tmaxI\tdeltaT"
            << "\tillPosedLowFraction\tillPosedHighFraction" << endl;
    }

    if (Pstream::master() && openPatches_.size())
    {
        fluxesFile_ = seriesFile::New(runTime, name(), "patchFluxes.dat");
        fluxesFile_().precision(12);
        fluxesFile_()
            << "# Granular volume flux [m3/s] of " << alphaName_
            << " out through each open patch (negative: in)" << nl
            << "# Time";
        for (const label patchi : openPatches_)
        {
            fluxesFile_() << tab << mesh_.boundaryMesh()[patchi].name();
        }
        fluxesFile_() << endl;
    }
}


void Foam::functionObjects::granularDiagnostics::writeDiagnostics()
{
    const volScalarField& alpha = lookupObject<volScalarField>(alphaName_);
    const volVectorField& U = lookupObject<volVectorField>("U");
    const incompressibleTwoPhaseMixture& mixture =
        lookupObject<incompressibleTwoPhaseMixture>("transportProperties");

    const scalarField& a = alpha.primitiveField();
    const scalarField& V = mesh_.V().field();
    const scalarField magSqrU(magSqr(U.primitiveField()));

    const scalar volume = gSum(a*V);
    const scalar kineticEnergy =
        0.5*mixture.rho1().value()*gSum(a*magSqrU*V);

    scalar maxMagU = 0;
    forAll(a, celli)
    {
        if (a[celli] >= 0.5)
        {
            maxMagU = max(maxMagU, magSqrU[celli]);
        }
    }
    maxMagU = Foam::sqrt(returnReduce(maxMagU, maxOp<scalar>()));

    const granularRheology& rheology =
        granularRheology::lookup(mesh_, alphaName_);
    const granularRheology::statistics& st = rheology.stats();
    // A re-read rheology may have another interval
    wellPosed_ = rheology.wellPosed();
    const scalar illPosed =
        st.illPosedLowFraction + st.illPosedHighFraction;

    Info<< "Granular phase: volume = " << volume
        << " (relative change " << (volume - volume0_)/max(volume0_, VSMALL)
        << "), kinetic energy = " << kineticEnergy
        << ", max |U| = " << maxMagU << nl
        << "    yielded " << st.yieldedFraction
        << ", capped " << st.capFraction
        << ", at pMin " << st.pMinFraction
        << ", max I " << st.maxI << nl
        << "    ill posed: I below " << wellPosed_.first() << ' '
        << st.illPosedLowFraction << ", above " << wellPosed_.second()
        << ' ' << st.illPosedHighFraction << endl;

    if (!illPosedWarned_ && illPosed > illPosedWarning)
    {
        illPosedWarned_ = true;
        OSstream& os = WarningInFunction;
        os  << "At time " << time_.timeName() << ", " << 100*illPosed
            << " % of the granular cells (" << 100*st.illPosedLowFraction
            << " % at low I, " << 100*st.illPosedHighFraction
            << " % at high I) are not capped at etaMax and lie outside"
            << " the range of I where the " << rheology.law().type()
            << " law of the " << rheology.type() << " rheology is well posed (";
        granularRheology::writeRange(os, wellPosed_)
            << "; Barker et al., JFM 2015): there short waves grow the faster"
            << " the finer the mesh, and the answer need not converge with it. ";
        if (rheology.law().type() == "BarkerGray")
        {
            os  << "Above the range, a larger muInf widens it (Barker & Gray,"
                << " JFM 2017). ";
        }
        else
        {
            os  << "The BarkerGray law and the nonlocalFluidity rheology are"
                << " well posed over a wider range. ";
        }
        os  << "Warned once; the shares of every step are in postProcessing/"
            << name() << "/granularDiagnostics.dat" << endl;
    }

    if (diagnosticsFile_.valid())
    {
        diagnosticsFile_()
            << time_.value() << tab << volume << tab << kineticEnergy
            << tab << maxMagU << tab << st.yieldedFraction
            << tab << st.capFraction << tab << st.pMinFraction
            << tab << st.maxI << tab << time_.deltaTValue()
            << tab << st.illPosedLowFraction
            << tab << st.illPosedHighFraction << endl;
    }
}


void Foam::functionObjects::granularDiagnostics::writeFluxes()
{
    if (openPatches_.empty())
    {
        return;
    }

    const surfaceScalarField& alphaPhi = lookupObject<surfaceScalarField>
    (
        IOobject::groupName
        (
            "alphaPhi0",
            lookupObject<volScalarField>(alphaName_).group()
        )
    );

    scalarField fluxes(openPatches_.size(), Zero);
    forAll(openPatches_, i)
    {
        fluxes[i] = gSum(alphaPhi.boundaryField()[openPatches_[i]]);
    }

    if (fluxesFile_.valid())
    {
        fluxesFile_() << time_.value();
        for (const scalar flux : fluxes)
        {
            fluxesFile_() << tab << flux;
        }
        fluxesFile_() << endl;
    }
}


void Foam::functionObjects::granularDiagnostics::updateWallShearStress()
{
    const volVectorField& U = lookupObject<volVectorField>("U");

    // The solver's own viscosity where it registers one (its wall values
    // are those of its wall flux), else the mixture's
    tmp<volScalarField> tmu;
    if (foundObject<volScalarField>("mu"))
    {
        tmu.cref(lookupObject<volScalarField>("mu"));
    }
    else
    {
        tmu = lookupObject<incompressibleTwoPhaseMixture>
        (
            "transportProperties"
        ).mu();
    }
    const volScalarField& mu = tmu();

    forAll(wallShearStress_.boundaryField(), patchi)
    {
        if (isA<wallFvPatch>(mesh_.boundary()[patchi]))
        {
            const vectorField n(mesh_.boundary()[patchi].nf());
            const vectorField tau
            (
                -mu.boundaryField()[patchi]*U.boundaryField()[patchi].snGrad()
            );
            wallShearStress_.boundaryFieldRef()[patchi] = tau - n*(n & tau);
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::granularDiagnostics::granularDiagnostics
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    alphaName_(),
    volume0_(0),
    wellPosed_(0, GREAT),
    illPosedWarned_(false),
    openPatches_(openPatches()),
    wallShearStress_
    (
        IOobject
        (
            "wallShearStress",
            runTime.timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh_,
        dimensionedVector("wallShearStress", dimPressure, Zero)
    )
{
    // A second one (granularInterFoam's own and one of controlDict) would
    // not register its field, and would write the series twice
    if
    (
        &mesh_.lookupObject<volVectorField>("wallShearStress")
     != &wallShearStress_
    )
    {
        FatalErrorInFunction
            << "Function object " << name << ": a field wallShearStress"
            << " exists already (granularInterFoam runs granularDiagnostics"
            << " itself: remove it from the functions of system/controlDict)"
            << exit(FatalError);
    }

    read(dict);

    wellPosed_ = granularRheology::lookup(mesh_, alphaName_).wellPosedRange();

    volume0_ = gSum
    (
        lookupObject<volScalarField>(alphaName_).primitiveField()
       *mesh_.V().field()
    );

    openFiles();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::granularDiagnostics::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);

    granularInput::checkKeywords
    (
        dict,
        wordList
        ({
            "type", "libs", "alpha", "enabled", "log", "region",
            "writeControl", "writeInterval", "executeControl",
            "executeInterval", "timeStart", "timeEnd"
        })
    );

    const wordList phases
    (
        lookupObject<IOdictionary>("transportProperties").get<wordList>
        (
            "phases"
        )
    );
    alphaName_ = dict.getOrDefault<word>
    (
        "alpha", IOobject::groupName("alpha", phases[0])
    );
    if (!foundObject<volScalarField>(alphaName_))
    {
        granularInput::fail
        (
            dict, "alpha",
            "keyword 'alpha' must name the granular phase fraction, "
          + alphaName_ + " is not a field of the run"
        );
    }

    return true;
}


bool Foam::functionObjects::granularDiagnostics::execute()
{
    writeDiagnostics();
    writeFluxes();
    updateWallShearStress();
    return true;
}


bool Foam::functionObjects::granularDiagnostics::write()
{
    // Run from controlDict, after the step's fields were written: write the
    // field of this step over that of the last
    if (time_.writeTime())
    {
        wallShearStress_.write();
    }
    return true;
}


// ************************************************************************* //
