/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "granularRheology.H"
#include "granularInput.H"
#include "fvcGrad.H"
#include "uncorrectedSnGrad.H"
#include "surfaceInterpolate.H"
#include "fvMesh.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(granularRheology, 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::volScalarField Foam::granularRheology::makeField
(
    const word& name,
    const fvMesh& mesh,
    const dimensionSet& dims,
    const scalar value
)
{
    return volScalarField
    (
        IOobject
        (
            name,
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE      // read() sets it from writeFields
        ),
        mesh,
        dimensionedScalar(name, dims, value)
    );
}


void Foam::granularRheology::evaluate
(
    const scalarField& gammaDot,
    const scalarField& pGrain,
    scalarField& I,
    scalarField& mu,
    scalarField& eta,
    scalarField& yielded
) const
{
    // Regularised rate, kept away from zero so that eta is defined (and
    // capped) in static zones for every regularisation
    scalarField gammaDotR(gammaDot.size());
    regularisation_->strainRate(gammaDot, gammaDotR);
    gammaDotR = max(gammaDotR, ROOTVSMALL);

    I = gammaDotR*d_/sqrt(pGrain/rhoS_);
    frictionLaw_->mu(I, mu);

    const scalar mus = frictionLaw_->staticFriction();
    forAll(eta, i)
    {
        eta[i] = min(mu[i]*pGrain[i]/gammaDotR[i], etaMax_);
        yielded[i] = (eta[i]*gammaDot[i] >= mus*pGrain[i]) ? 1 : 0;
    }
}


void Foam::granularRheology::updateGrainPressure()
{
    const fvMesh& mesh = U_.mesh();

    const auto* pPtr = mesh.findObject<volScalarField>(pName_);
    const auto* ghPtr = mesh.findObject<volScalarField>(ghName_);

    if (!pPtr || !ghPtr)
    {
        // The solver's pressure does not exist yet (construction)
        return;
    }

    const volScalarField& p = *pPtr;
    const volScalarField& gh = *ghPtr;

    pGrain_.primitiveFieldRef() =
        max(p.primitiveField() - rhoAmbient_*gh.primitiveField() - pAmbient_, pMin_);

    auto& pGrainBf = pGrain_.boundaryFieldRef();
    forAll(pGrainBf, patchi)
    {
        pGrainBf[patchi] = max
        (
            p.boundaryField()[patchi]
          - rhoAmbient_*gh.boundaryField()[patchi]
          - pAmbient_,
            pMin_
        );
    }
}


void Foam::granularRheology::updateStatistics()
{
    const fvMesh& mesh = U_.mesh();
    const auto* alphaPtr =
        alphaName_.empty()
      ? nullptr
      : mesh.findObject<volScalarField>(alphaName_);

    const scalarField& eta = eta_.primitiveField();
    const scalarField& p = pGrain_.primitiveField();

    label n = 0, nCap = 0, nPMin = 0, nYielded = 0;
    scalar maxI = 0, maxEta = 0;

    forAll(eta, celli)
    {
        if (alphaPtr && (*alphaPtr)[celli] < 0.5)
        {
            continue;
        }
        ++n;
        if (eta[celli] >= etaMax_*(1 - SMALL)) ++nCap;
        if (p[celli] <= pMin_) ++nPMin;
        if (yielded_[celli] > 0.5) ++nYielded;
        maxI = max(maxI, I_[celli]);
        maxEta = max(maxEta, eta[celli]);
    }

    reduce(n, sumOp<label>());
    reduce(nCap, sumOp<label>());
    reduce(nPMin, sumOp<label>());
    reduce(nYielded, sumOp<label>());
    reduce(maxI, maxOp<scalar>());
    reduce(maxEta, maxOp<scalar>());

    const scalar norm = 1.0/max(n, 1);
    stats_.nCells = n;
    stats_.capFraction = nCap*norm;
    stats_.pMinFraction = nPMin*norm;
    stats_.yieldedFraction = nYielded*norm;
    stats_.maxI = maxI;
    stats_.maxEta = maxEta;
}


void Foam::granularRheology::update()
{
    gradU_ = fvc::grad(U_);
    gammaDot_ = sqrt(2.0)*mag(symm(gradU_));

    evaluate
    (
        gammaDot_.primitiveField(),
        pGrain_.primitiveField(),
        I_.primitiveFieldRef(),
        muI_.primitiveFieldRef(),
        eta_.primitiveFieldRef(),
        yielded_.primitiveFieldRef()
    );

    forAll(eta_.boundaryField(), patchi)
    {
        evaluate
        (
            gammaDot_.boundaryField()[patchi],
            pGrain_.boundaryField()[patchi],
            I_.boundaryFieldRef()[patchi],
            muI_.boundaryFieldRef()[patchi],
            eta_.boundaryFieldRef()[patchi],
            yielded_.boundaryFieldRef()[patchi]
        );
    }

    updateStatistics();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularRheology::granularRheology
(
    const dictionary& dict,
    const volVectorField& U,
    const word& alphaName,
    const scalar rhoAmbient
)
:
    U_(U),
    alphaName_(alphaName),
    rhoAmbientDefault_(rhoAmbient),
    frictionLaw_(nullptr),
    regularisation_(nullptr),
    d_(0),
    rhoS_(0),
    phi_(0),
    pMin_(0),
    etaMax_(0),
    rhoAmbient_(0),
    pAmbient_(0),
    pName_("p"),
    ghName_("gh"),
    pGrain_(makeField("pGrain", U.mesh(), dimPressure, 0)),
    gradU_
    (
        IOobject
        (
            "granularRheology:gradU",
            U.mesh().time().timeName(),
            U.mesh(),
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        U.mesh(),
        dimensionedTensor("gradU", dimless/dimTime, Zero)
    ),
    gammaDot_(makeField("gammaDot", U.mesh(), dimless/dimTime, 0)),
    I_(makeField("I", U.mesh(), dimless, 0)),
    muI_(makeField("muI", U.mesh(), dimless, 0)),
    eta_(makeField("eta", U.mesh(), dimPressure*dimTime, 0)),
    yielded_(makeField("yielded", U.mesh(), dimless, 0))
{
    read(dict);
    pGrain_ == dimensionedScalar("pMin", dimPressure, pMin_);
    correct();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::granularRheology::nu() const
{
    return tmp<volScalarField>::New
    (
        "nuGranular",
        eta_/dimensionedScalar("rhoBulk", dimDensity, bulkDensity())
    );
}


Foam::tmp<Foam::surfaceScalarField> Foam::granularRheology::etaFace() const
{
    const fvMesh& mesh = U_.mesh();

    // The normal derivative across the face, with the non-orthogonal
    // correction of the corrected snGrad scheme from the same cell gradient
    const surfaceVectorField nf(mesh.Sf()/mesh.magSf());
    surfaceTensorField gradUf(fvc::interpolate(gradU_));
    const surfaceVectorField snGradU
    (
        fv::uncorrectedSnGrad<vector>::snGrad
        (
            U_, mesh.nonOrthDeltaCoeffs(), "snGrad(U)"
        )
      + (mesh.nonOrthCorrectionVectors() & gradUf)
    );
    gradUf += nf*(snGradU - (nf & gradUf));

    const surfaceScalarField gammaDotf(sqrt(2.0)*mag(symm(gradUf)));
    const surfaceScalarField pGrainf(fvc::interpolate(pGrain_));

    auto tetaf = tmp<surfaceScalarField>::New
    (
        IOobject
        (
            "etaf",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh,
        dimensionedScalar("etaf", eta_.dimensions(), 0)
    );
    surfaceScalarField& etaf = tetaf.ref();

    // I, mu and yielded on the faces are not kept
    {
        scalarField I(etaf.size()), mu(etaf.size()), yielded(etaf.size());
        evaluate
        (
            gammaDotf.primitiveField(), pGrainf.primitiveField(),
            I, mu, etaf.primitiveFieldRef(), yielded
        );
    }

    forAll(etaf.boundaryField(), patchi)
    {
        scalarField& etafp = etaf.boundaryFieldRef()[patchi];
        scalarField I(etafp.size()), mu(etafp.size()), yielded(etafp.size());
        evaluate
        (
            gammaDotf.boundaryField()[patchi], pGrainf.boundaryField()[patchi],
            I, mu, etafp, yielded
        );
    }

    return tetaf;
}


Foam::tmp<Foam::scalarField>
Foam::granularRheology::nu(const label patchi) const
{
    return eta_.boundaryField()[patchi]/bulkDensity();
}


void Foam::granularRheology::correct()
{
    updateGrainPressure();
    update();
}


void Foam::granularRheology::correct(const volScalarField& pGrainUnclipped)
{
    pGrain_ = max(pGrainUnclipped, dimensionedScalar("pMin", dimPressure, pMin_));
    update();
}


bool Foam::granularRheology::read(const dictionary& dict)
{
    using namespace granularInput;

    frictionLaw_ = frictionLaw::New(dict);
    regularisation_ = regularisation::New(dict);

    d_ = get(dict, "d", dimLength, "grain diameter", range::positive());
    rhoS_ = get
    (
        dict, "rhoS", dimDensity, "grain material density",
        range::positive()
    );
    phi_ = get
    (
        dict, "phi", dimless, "solid volume fraction",
        range::between(0, 1, false, true)
    );
    pMin_ = get
    (
        dict, "pMin", dimPressure, "grain pressure floor",
        range::nonNegative()
    );
    etaMax_ = get
    (
        dict, "etaMax", dimPressure*dimTime, "viscosity cap",
        range::positive()
    );
    rhoAmbient_ = getOrDefault
    (
        dict, "rhoAmbient", dimDensity, "density of the ambient fluid",
        range::nonNegative(), rhoAmbientDefault_
    );
    pAmbient_ = getOrDefault
    (
        dict, "pAmbient", dimPressure,
        "ambient pressure at the reference height",
        range::between(-GREAT, GREAT, true, true), 0
    );
    pName_ = dict.getOrDefault<word>("p", "p");
    ghName_ = dict.getOrDefault<word>("gh", "gh");

    const IOobject::writeOption w =
        dict.getOrDefault<bool>("writeFields", true)
      ? IOobject::AUTO_WRITE
      : IOobject::NO_WRITE;

    for (volScalarField* f : {&pGrain_, &I_, &muI_, &eta_, &yielded_})
    {
        f->writeOpt() = w;
    }

    writeSummary(Info);

    return true;
}


void Foam::granularRheology::writeSummary(Ostream& os) const
{
    os  << "granularRheology:" << nl
        << "    friction law    ";
    frictionLaw_->write(os);
    const Pair<scalar> wp = frictionLaw_->wellPosedRange();
    os  << nl << "    well posed for  " << wp.first() << " < I < "
        << wp.second() << nl
        << "    regularisation  ";
    regularisation_->write(os);
    os  << nl
        << "    grains          d " << d_ << " m, rhoS " << rhoS_
        << " kg/m3, phi " << phi_ << ", bulk density " << bulkDensity()
        << " kg/m3" << nl
        << "    limits          pMin " << pMin_ << " Pa, etaMax " << etaMax_
        << " Pa s" << nl
        << "    pGrain          max(" << pName_ << " - " << rhoAmbient_
        << "*" << ghName_ << " - " << pAmbient_ << ", pMin)" << nl << endl;
}


// ************************************************************************* //
