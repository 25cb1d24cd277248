/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "localMuI.H"
#include "granularInputSelect.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace granularRheologies
{
    defineTypeNameAndDebug(localMuI, 0);
    addToRunTimeSelectionTable(granularRheology, localMuI, dictionary);

    static const granularInput::addCoefficients<granularRheology, localMuI>
        addLocalMuICoefficients;

    static const addRheologyDeclarations<localMuI> addLocalMuIDeclarations;
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::granularRheologies::localMuI::evaluate
(
    const scalarField& gammaDot,
    const scalarField& pGrain,
    scalarField& I,
    scalarField& mu,
    scalarField& eta,
    scalarField& yielded
) const
{
    scalarField gammaDotR;
    rateAndInertialNumber(gammaDot, pGrain, gammaDotR, I);
    frictionLaw_->mu(I, mu);

    const scalar mus = frictionLaw_->staticFriction();
    forAll(eta, i)
    {
        const scalar e = mu[i]*pGrain[i]/gammaDotR[i];
        eta[i] = (std::isnan(e) || e < etaMax_) ? e : etaMax_;
        yielded[i] =
            (!std::isnan(e) && eta[i]*gammaDot[i] >= mus*pGrain[i]) ? 1 : 0;
    }
}


// * * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * //

void Foam::granularRheologies::localMuI::correctViscosity()
{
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
}


void Foam::granularRheologies::localMuI::readModel(const dictionary& dict)
{
    if (dict.isDict(typeName + "Coeffs"))
    {
        granularInput::checkKeywords(dict.subDict(typeName + "Coeffs"), wordList());
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularRheologies::localMuI::localMuI
(
    const dictionary& dict,
    const volVectorField& U,
    const word& alphaName,
    const scalar rhoAmbient,
    const wordList& ownerKeywords
)
:
    granularRheology(typeName, dict, U, alphaName, rhoAmbient, ownerKeywords)
{
    construct(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::granularInput::coefficientList&
Foam::granularRheologies::localMuI::coefficients()
{
    static const granularInput::coefficientList list;
    return list;
}


Foam::tmp<Foam::surfaceScalarField>
Foam::granularRheologies::localMuI::etaFace() const
{
    scalarField gammaDotf, pGrainf;
    List<scalarField> gammaDotPatch, pGrainPatch;
    faceStrainRateAndPressure(gammaDotf, pGrainf, gammaDotPatch, pGrainPatch);

    tmp<surfaceScalarField> tetaf(newFaceViscosity());
    surfaceScalarField& etaf = tetaf.ref();

    // I, mu and yielded on the faces are not kept
    const auto evaluateFaces = [&]
    (
        const scalarField& gammaDotFaces,
        const scalarField& pGrainFaces,
        scalarField& eta
    )
    {
        scalarField I(eta.size()), mu(eta.size()), yielded(eta.size());
        evaluate(gammaDotFaces, pGrainFaces, I, mu, eta, yielded);
    };

    evaluateFaces(gammaDotf, pGrainf, etaf.primitiveFieldRef());
    forAll(etaf.boundaryField(), patchi)
    {
        evaluateFaces
        (
            gammaDotPatch[patchi],
            pGrainPatch[patchi],
            etaf.boundaryFieldRef()[patchi]
        );
    }

    return tetaf;
}


// ************************************************************************* //
