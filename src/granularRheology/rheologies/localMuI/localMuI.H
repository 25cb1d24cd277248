/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::granularRheologies::localMuI

Description
    The local mu(I) viscoplastic rheology of dense granular flows (GDR MiDi,
    Eur. Phys. J. E 2004; Jop, Forterre & Pouliquen, Nature 2006): the
    friction coefficient is a function of the local inertial number only,
    \verbatim
        I         = min(gammaDotR d/sqrt(pGrain/rhoS), IMax)
        muI       = frictionLaw(I)
        eta       = min(muI pGrain/gammaDotR, etaMax)      [Pa s]
    \endverbatim
    with gammaDotR the regularised strain rate and the shared quantities of
    granularRheology. It has no length scale: a layer of any depth flows
    once tan(theta) > mus (no h_stop) and the velocity stops where the
    friction falls below mus (no creep); nonlocalFluidity adds both.

    The face viscosity (etaFace) is the same law evaluated with the face
    strain rate and the interpolated pGrain, so that the stress a face
    carries follows mu(I) p of that face.

    It reads no keyword of its own (a localMuICoeffs sub-dictionary, which
    the family allows, must be empty).

Usage
    In the granular phase's muICoeffs (see granularRheology):
    \verbatim
        rheology        localMuI;       // the default
    \endverbatim

SourceFiles
    localMuI.C

\*---------------------------------------------------------------------------*/

#ifndef granularRheologies_localMuI_H
#define granularRheologies_localMuI_H

#include "granularRheology.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace granularRheologies
{

/*---------------------------------------------------------------------------*\
                          Class localMuI Declaration
\*---------------------------------------------------------------------------*/

class localMuI
:
    public granularRheology
{
    // Private Member Functions

        //- The pointwise law on one set of values
        void evaluate
        (
            const scalarField& gammaDot,
            const scalarField& pGrain,
            scalarField& I,
            scalarField& mu,
            scalarField& eta,
            scalarField& yielded
        ) const;


protected:

    // Protected Member Functions

        virtual void correctViscosity() override;

        //- No coefficients: a localMuICoeffs sub-dictionary must be empty
        virtual void readModel(const dictionary& dict) override;

        virtual void writeModelSummary(Ostream&) const override
        {}


public:

    //- Runtime type information
    TypeName("localMuI");


    // Constructors

        localMuI
        (
            const dictionary& dict,
            const volVectorField& U,
            const word& alphaName,
            const scalar rhoAmbient,
            const wordList& ownerKeywords
        );


    //- Destructor
    virtual ~localMuI() = default;


    // Member Functions

        //- No coefficients
        static const granularInput::coefficientList& coefficients();

        //- No word keywords
        static HashTable<wordList> options()
        {
            return HashTable<wordList>();
        }

        //- No matrix of its own
        static wordList solvedFields()
        {
            return wordList();
        }

        virtual tmp<surfaceScalarField> etaFace() const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granularRheologies
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
