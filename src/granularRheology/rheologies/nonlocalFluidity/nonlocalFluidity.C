/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "nonlocalFluidity.H"
#include "JopPouliquen.H"
#include "granularInputSelect.H"
#include "addToRunTimeSelectionTable.H"
#include "fvm.H"
#include "fvc.H"
#include "fvMatrices.H"
#include "linear.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

// Before the registration below, which reads them (one translation unit:
// static objects are constructed in the order of their definitions)
const Foam::word Foam::granularRheologies::nonlocalFluidity::fieldName
(
    "fluidity"
);


const Foam::Enum
<
    Foam::granularRheologies::nonlocalFluidity::localFluidityType
>
Foam::granularRheologies::nonlocalFluidity::localFluidityTypeNames
({
    { localFluidityType::linear, "linear" },
    { localFluidityType::JopPouliquen, "JopPouliquen" },
});


namespace Foam
{
namespace granularRheologies
{
    defineTypeNameAndDebug(nonlocalFluidity, 0);
    addToRunTimeSelectionTable(granularRheology, nonlocalFluidity, dictionary);

    static const granularInput::addCoefficients
    <
        granularRheology, nonlocalFluidity
    > addNonlocalFluidityCoefficients;

    static const addRheologyDeclarations<nonlocalFluidity>
        addNonlocalFluidityDeclarations;
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::IOobject Foam::granularRheologies::nonlocalFluidity::fluidityIO
(
    const fvMesh& mesh
)
{
    IOobject io
    (
        fieldName,
        mesh.time().timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    );
    if (!io.typeHeaderOk<volScalarField>(true))
    {
        FatalIOError
        (
            FUNCTION_NAME, __FILE__, __LINE__, io.objectPath(), -1, -1
        )   << "rheology " << typeName << " needs the granular fluidity g,"
            << " the volScalarField 'fluidity' [1/s] of the start time: file "
            << io.objectPath() << " is missing or not a volScalarField (see"
            << " the tutorials' 0.orig/fluidity: g = 0 on walls, zeroGradient"
            << " elsewhere)" << exit(FatalIOError);
    }
    return io;
}


void Foam::granularRheologies::nonlocalFluidity::checkFluidity() const
{
    const auto refuse = [this](const string& why)
    {
        FatalIOError
        (
            FUNCTION_NAME, __FILE__, __LINE__, g_.objectPath(), -1, -1
        )   << "The granular fluidity of rheology " << typeName << " (file "
            << g_.objectPath() << "): " << why.c_str()
            << exit(FatalIOError);
    };

    if (g_.dimensions() != dimless/dimTime)
    {
        OStringStream got;
        got << g_.dimensions();
        refuse
        (
            "keyword 'dimensions' must be [0 0 -1 0 0 0 0] (1/s), got "
          + got.str()
        );
    }

    const auto check = [&](const scalarField& values, const string& where)
    {
        forAll(values, i)
        {
            if (!std::isfinite(values[i]) || values[i] < 0)
            {
                refuse
                (
                    where + " must hold finite values >= 0 (a fluidity),"
                    " got " + Foam::name(values[i])
                );
            }
        }
    };

    check(g_.primitiveField(), "keyword 'internalField'");
    forAll(g_.boundaryField(), patchi)
    {
        check
        (
            g_.boundaryField()[patchi],
            "the boundaryField of patch "
          + g_.boundaryField()[patchi].patch().name()
        );
    }
}


inline void Foam::granularRheologies::nonlocalFluidity::sourceCoeffs
(
    const scalar I,
    scalar& P,
    scalar& Q
) const
{
    if (localFluidity_ == localFluidityType::linear)
    {
        P = 1;
        Q = mus_ + b_*I;
    }
    else
    {
        P = 1 + I/I0_;
        Q = mus_ + mu2_*I/I0_;
    }
}


Foam::scalarField Foam::granularRheologies::nonlocalFluidity::localFluidity
(
    const scalarField& gammaDotR,
    const scalarField& I
) const
{
    scalarField gLoc(I.size());
    forAll(gLoc, i)
    {
        scalar P, Q;
        sourceCoeffs(I[i], P, Q);
        gLoc[i] = gammaDotR[i]*P/Q;
    }
    return gLoc;
}


Foam::tmp<Foam::surfaceScalarField>
Foam::granularRheologies::nonlocalFluidity::diffusivity() const
{
    const fvMesh& mesh = U_.mesh();

    auto tD = tmp<surfaceScalarField>::New
    (
        scratchIO("fluidityDiffusivity", mesh),
        mesh,
        dimensionedScalar("D", dimArea, sqr(A_*d_))
    );

    const auto* alphaPtr =
        alphaName_.empty()
      ? nullptr
      : mesh.findObject<volScalarField>(alphaName_);

    if (!alphaPtr)
    {
        return tD;
    }

    // Zero flux across the free surface: only faces between granular cells
    // conduct, and boundary faces on the grains' side
    const volScalarField& alpha = *alphaPtr;
    surfaceScalarField& D = tD.ref();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    forAll(nei, facei)
    {
        if (alpha[own[facei]] < 0.5 || alpha[nei[facei]] < 0.5)
        {
            D[facei] = 0;
        }
    }
    forAll(D.boundaryField(), patchi)
    {
        const fvPatchScalarField& alphap = alpha.boundaryField()[patchi];
        const scalarField alphaP(alphap.patchInternalField());
        const scalarField alphaN
        (
            alphap.coupled()
          ? alphap.patchNeighbourField()
          : tmp<scalarField>(alphaP)
        );
        scalarField& Dp = D.boundaryFieldRef()[patchi];
        forAll(Dp, facei)
        {
            if (alphaP[facei] < 0.5 || alphaN[facei] < 0.5)
            {
                Dp[facei] = 0;
            }
        }
    }

    return tD;
}


void Foam::granularRheologies::nonlocalFluidity::solveFluidity
(
    const scalarField& gammaDotR,
    const scalarField& I
)
{
    const fvMesh& mesh = U_.mesh();

    volScalarField::Internal source
    (
        scratchIO("fluiditySource", mesh),
        mesh,
        dimensionedScalar("source", dimless/dimTime, 0)
    );
    volScalarField::Internal rate
    (
        scratchIO("fluidityRate", mesh),
        mesh,
        dimensionedScalar("rate", dimless, 0)
    );
    forAll(source, i)
    {
        scalar P, Q;
        sourceCoeffs(I[i], P, Q);
        source[i] = gammaDotR[i]*P;
        rate[i] = Q;
    }

    fvScalarMatrix gEqn
    (
        dimensionedScalar("t0", dimTime, t0_)*fvm::ddt(g_)
     ==
        fvm::laplacian(diffusivity(), g_)
      + source
      - fvm::Sp(rate, g_)
    );

    // The material rate: t0 (dg/dt + U.grad(g)), the advection in the
    // non-conservative form div(phi g) - g div(phi), with the solver's
    // volumetric flux (none in a case without one: the test application)
    const auto* phiPtr = mesh.findObject<surfaceScalarField>("phi");
    if (phiPtr)
    {
        const dimensionedScalar t0("t0", dimTime, t0_);
        gEqn += t0*(fvm::div(*phiPtr, g_) - fvm::Sp(fvc::div(*phiPtr), g_));
    }

    gEqn.solve();
    ++nSolves_;

    // The viscosity cap as a floor of the fluidity
    scalarField& g = g_.primitiveFieldRef();
    const scalarField& p = pGrain_.primitiveField();
    forAll(g, i)
    {
        const scalar floor = p[i]/etaMax_;
        if (!std::isnan(g[i]) && !(g[i] >= floor))
        {
            g[i] = floor;
        }
    }
    g_.correctBoundaryConditions();
}


void Foam::granularRheologies::nonlocalFluidity::evaluate
(
    const scalarField& gammaDot,
    const scalarField& pGrain,
    const scalarField& g,
    scalarField& mu,
    scalarField& eta,
    scalarField& yielded
) const
{
    forAll(eta, i)
    {
        const scalar e = pGrain[i]/cappedFluidity(g[i], pGrain[i]);
        eta[i] = (std::isnan(e) || e < etaMax_) ? e : etaMax_;
        const scalar tau = eta[i]*gammaDot[i];
        mu[i] =
            (std::isnan(pGrain[i]) || pGrain[i] > 0) ? tau/pGrain[i] : 0;
        yielded[i] = (!std::isnan(e) && tau >= mus_*pGrain[i]) ? 1 : 0;
    }
}


// * * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * //

void Foam::granularRheologies::nonlocalFluidity::correctViscosity()
{
    const fvMesh& mesh = U_.mesh();
    {
        scalarField gammaDotR;
        rateAndInertialNumber
        (
            gammaDot_.primitiveField(), pGrain_.primitiveField(), gammaDotR,
            I_.primitiveFieldRef()
        );

        // From the first time step on (not on construction, which sees the
        // fluidity read), once per call: each outer corrector
        if (mesh.time().timeIndex() != constructionTimeIndex_)
        {
            solveFluidity(gammaDotR, I_.primitiveField());
        }

        // The nonlocal factor g_loc/g of the cells, for etaFace()
        const scalarField gLoc(localFluidity(gammaDotR, I_.primitiveField()));
        const scalarField& g = g_.primitiveField();
        const scalarField& p = pGrain_.primitiveField();
        scalarField& r = ratio_.primitiveFieldRef();
        forAll(r, i)
        {
            r[i] = gLoc[i]/cappedFluidity(g[i], p[i]);
        }
    }

    evaluate
    (
        gammaDot_.primitiveField(),
        pGrain_.primitiveField(),
        g_.primitiveField(),
        muI_.primitiveFieldRef(),
        eta_.primitiveFieldRef(),
        yielded_.primitiveFieldRef()
    );

    forAll(eta_.boundaryField(), patchi)
    {
        scalarField gammaDotR;
        rateAndInertialNumber
        (
            gammaDot_.boundaryField()[patchi], pGrain_.boundaryField()[patchi],
            gammaDotR, I_.boundaryFieldRef()[patchi]
        );

        // On a wall the wall cell's fluidity and factor: the boundary value
        // of g is the condition the diffusion sees (g = 0 on walls), whose
        // viscosity etaMax would pin the wall cell where the patch viscosity
        // enters the stress (interpolated cell viscosities, stock
        // interFoam), and cap every wall face whatever A (with A = 0 the
        // condition has no effect)
        const fvPatchScalarField& gp = g_.boundaryField()[patchi];
        const bool coupled = gp.coupled();
        evaluate
        (
            gammaDot_.boundaryField()[patchi],
            pGrain_.boundaryField()[patchi],
            coupled ? scalarField(gp) : gp.patchInternalField()(),
            muI_.boundaryFieldRef()[patchi],
            eta_.boundaryFieldRef()[patchi],
            yielded_.boundaryFieldRef()[patchi]
        );
        if (!coupled)
        {
            ratio_.boundaryFieldRef()[patchi] =
                ratio_.boundaryField()[patchi].patchInternalField();
        }
    }
    ratio_.correctBoundaryConditions();
}


void Foam::granularRheologies::nonlocalFluidity::readModel
(
    const dictionary& dict
)
{
    const dictionary& coeffs = dict.optionalSubDict(typeName + "Coeffs");
    if (dict.isDict(typeName + "Coeffs"))
    {
        wordList names(coefficients().names());
        names.append(options().sortedToc());
        granularInput::checkKeywords(coeffs, names);
    }

    A_ = coefficients().get(coeffs, "A");
    t0_ = coefficients().get(coeffs, "t0");

    localFluidity_ = localFluidityType::linear;
    if (coeffs.found("localFluidity", keyType::LITERAL))
    {
        const ITstream& is =
            coeffs.findEntry("localFluidity", keyType::LITERAL)->stream();
        if
        (
            is.size() != 1 || !is[0].isWord()
         || !localFluidityTypeNames.found(is[0].wordToken())
        )
        {
            granularInput::fail
            (
                coeffs, "localFluidity",
                "keyword 'localFluidity' must be linear (Kamrin & Henann"
                " 2015) or JopPouliquen (Dunatunga & Kamrin 2022)"
            );
        }
        localFluidity_ = localFluidityTypeNames[is[0].wordToken()];
    }

    // The local law of the fluidity is the linear one of mus, mu2 and I0, or
    // Jop-Pouliquen's itself: another law's shape is not taken
    if (frictionLaw_->type() != frictionLaws::JopPouliquen::typeName)
    {
        granularInput::fail
        (
            dict, "frictionLaw",
            "rheology " + typeName + " takes mus, mu2 and I0 of frictionLaw "
          + frictionLaws::JopPouliquen::typeName + " (b = (mu2 - mus)/I0),"
            " not " + frictionLaw_->type()
        );
    }
    mus_ = frictionLaw_->staticFriction();
    mu2_ = frictionLaw_->limitingFriction();
    I0_ = frictionLaw_->inertialNumberScale();
    b_ = (mu2_ - mus_)/I0_;
    if (!(b_ > 0))
    {
        granularInput::fail
        (
            dict, "mu2",
            "rheology " + typeName + " needs b = (mu2 - mus)/I0 > 0"
        );
    }
}


Foam::Pair<Foam::scalar>
Foam::granularRheologies::nonlocalFluidity::wellPosedRange() const
{
    if (A_ > 0)
    {
        return Pair<scalar>(0, GREAT);
    }
    return granularRheology::wellPosedRange();
}


void Foam::granularRheologies::nonlocalFluidity::writeModelSummary
(
    Ostream& os
) const
{
    os  << "    nonlocal        A " << A_ << ", t0 " << t0_ << " s, b "
        << b_ << ", local fluidity "
        << localFluidityTypeNames[localFluidity_] << nl
        << "                    xi = A d/sqrt|mu - mus|, h_stop = "
        << constant::mathematical::piByTwo*A_ << " d/sqrt(tan(theta) - "
        << mus_ << ") (g = 0 at the base)" << nl
        << "                    time step at most t0 (granularInterFoam)" << nl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularRheologies::nonlocalFluidity::nonlocalFluidity
(
    const dictionary& dict,
    const volVectorField& U,
    const word& alphaName,
    const scalar rhoAmbient,
    const wordList& ownerKeywords
)
:
    granularRheology(typeName, dict, U, alphaName, rhoAmbient, ownerKeywords),
    localFluidity_(localFluidityType::linear),
    A_(0),
    t0_(0),
    mus_(0),
    mu2_(0),
    I0_(0),
    b_(0),
    g_(fluidityIO(U.mesh()), U.mesh()),
    ratio_
    (
        scratchIO("fluidityRatio", U.mesh()),
        U.mesh(),
        dimensionedScalar("ratio", dimless, 1),
        calculatedFvPatchScalarField::typeName
    ),
    constructionTimeIndex_(U.mesh().time().timeIndex()),
    nSolves_(0)
{
    checkFluidity();
    construct(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::granularInput::coefficientList&
Foam::granularRheologies::nonlocalFluidity::coefficients()
{
    using granularInput::range;
    static const granularInput::coefficientList list
    ({
        {
            "A", dimless, "nonlocal amplitude (xi = A d/sqrt|mu - mus|)",
            range::between(0, 100, true, true)
        },
        {
            "t0", dimTime, "relaxation time of the fluidity",
            range::between(0, 1e6, false, true)
        }
    });
    return list;
}


Foam::HashTable<Foam::wordList>
Foam::granularRheologies::nonlocalFluidity::options()
{
    HashTable<wordList> table;
    table.set("localFluidity", localFluidityTypeNames.sortedToc());
    return table;
}


Foam::wordList Foam::granularRheologies::nonlocalFluidity::solvedFields()
{
    return wordList({fieldName, fieldName + "Final"});
}


Foam::tmp<Foam::surfaceScalarField>
Foam::granularRheologies::nonlocalFluidity::etaFace() const
{
    const surfaceScalarField ratiof(linearInterpolate(ratio_));

    scalarField gammaDotf, pGrainf;
    List<scalarField> gammaDotPatch, pGrainPatch;
    faceStrainRateAndPressure(gammaDotf, pGrainf, gammaDotPatch, pGrainPatch);

    tmp<surfaceScalarField> tetaf(newFaceViscosity());
    surfaceScalarField& etaf = tetaf.ref();

    // The local law's face viscosity (uncapped) times the factor, capped
    const auto evaluateFaces = [this]
    (
        const scalarField& gammaDot,
        const scalarField& pGrain,
        const scalarField& r,
        scalarField& eta
    )
    {
        scalarField gammaDotR, I;
        rateAndInertialNumber(gammaDot, pGrain, gammaDotR, I);
        forAll(eta, i)
        {
            scalar P, Q;
            sourceCoeffs(I[i], P, Q);
            const scalar e = (Q/P)*pGrain[i]/gammaDotR[i]*r[i];
            eta[i] = (std::isnan(e) || e < etaMax_) ? e : etaMax_;
        }
    };

    evaluateFaces(gammaDotf, pGrainf, ratiof.primitiveField(), etaf.primitiveFieldRef());
    forAll(etaf.boundaryField(), patchi)
    {
        evaluateFaces
        (
            gammaDotPatch[patchi],
            pGrainPatch[patchi],
            ratiof.boundaryField()[patchi],
            etaf.boundaryFieldRef()[patchi]
        );
    }

    return tetaf;
}


// ************************************************************************* //
