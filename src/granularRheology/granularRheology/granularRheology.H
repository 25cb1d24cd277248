/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::granularRheology

Description
    The local mu(I) viscoplastic rheology of dense granular flows (GDR MiDi
    2004; Jop, Forterre & Pouliquen, Nature 2006) evaluated on a mesh.

    From the velocity U and the pressure the grains feel, pGrain:
    \verbatim
        gammaDot  = sqrt(2) |symm(grad U)|      (= |du/dz| in simple shear)
        gammaDotR = regularisation(gammaDot)
        I         = min(gammaDotR d/sqrt(pGrain/rhoS), IMax)
        mu        = frictionLaw(I)
        eta       = min(mu pGrain/gammaDotR, etaMax)      [Pa s]
        nu        = eta/(phi rhoS)                        [m2/s]
        yielded   = 1 where eta gammaDot >= mus pGrain (Drucker-Prager), else 0
    \endverbatim
    with d the grain diameter, rhoS the grain material density and phi the
    solid fraction, so that phi rhoS is the bulk density of the granular
    phase: I uses rhoS, the kinematic viscosity the bulk density.

    The pressure the grains feel is the total pressure p (the solver's
    p = p_rgh + rho gh) less the hydrostatic pressure of the ambient fluid:
    \verbatim
        pGrain = max(p - rhoAmbient gh - pAmbient, pMin)
    \endverbatim
    where gh = g.(x - x_ref) is the solver's field. In hydrostatic ambient
    fluid p - rhoAmbient gh is uniform and equal to the ambient pressure at
    the reference height; with OpenFOAM's usual p_rgh = 0 on an atmosphere
    patch it is 0, so pAmbient = 0 (the default) makes pGrain vanish at the
    free surface and equal the weight of the grains above, less buoyancy,
    inside the layer. pMin > 0 keeps I finite and eta > 0 as p -> 0.
    Until the solver's pressure exists (on construction), pGrain = pMin.

    I is bounded at IMax = 1e100 so that mu(I) and eta stay finite whatever
    pMin: OpenFOAM reads values up to 1e-300 as 0, so pMin = 1e-300 is a
    floor of zero and pGrain may vanish (hence pMin 0 is accepted: it cannot
    be told from 1e-300). Below the bound I is the plain quotient, so the
    bound changes nothing where the pressure floor is not degenerate. A NaN
    strain rate or pressure (a flow that blew up, with floating-point traps
    off) is not bounded: pGrain, I, mu and eta are NaN there, and so are
    the maxima of the statistics.

    The dictionary may hold only the keywords of this class, of the selected
    friction law and regularisation, and those of the other laws and
    regularisations (the tutorials pass all of them through: they are listed
    once on the log as unused, and their values must lie in the ranges their
    own models give them); any other keyword is an error naming the closest
    known one.

    The fields pGrain, gammaDot, I, muI, eta and yielded are registered and
    written with the solver's fields when writeFields is on (default).

Usage
    In the granular phase of constant/transportProperties (stock interFoam
    with the muI viscosityModel, or granularInterFoam):
    \verbatim
    muICoeffs
    {
        frictionLaw     JopPouliquen;   // or BarkerGray, ...
        mus             0.382;
        mu2             0.643;
        I0              0.279;

        regularisation  cap;            // or ChauchatMedale (lambda)

        d               5e-4;           // grain diameter [m], (0, 1]
        rhoS            2450;           // grain density [kg/m3], (0, 1e5]
        phi             0.6;            // solid fraction, (0, 1]
        pMin            1e-3;           // pressure floor [Pa], [0, 1e6]
        etaMax          50;             // viscosity cap [Pa s], (0, 1e12]

        // Optional
        p               p;              // pressure field name
        gh              gh;             // gravity potential field name
        pAmbient        0;              // [Pa], [-1e9, 1e9]
        rhoAmbient      1;              // [kg/m3], [0, 1e5], default: the
                                        // other phase
        writeFields     true;
    }
    \endverbatim

SourceFiles
    granularRheology.C

\*---------------------------------------------------------------------------*/

#ifndef granularRheology_H
#define granularRheology_H

#include "frictionLaw.H"
#include "regularisation.H"
#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class granularRheology Declaration
\*---------------------------------------------------------------------------*/

class granularRheology
{
public:

    //- Cell statistics of the last correct()
    struct statistics
    {
        //- Cells counted: granular cells (alpha >= 0.5) if alpha is known
        label nCells = 0;
        //- Fraction of them where eta is capped at etaMax
        scalar capFraction = 0;
        //- Fraction of them where the pressure is floored at pMin
        scalar pMinFraction = 0;
        //- Fraction of them that are yielded
        scalar yieldedFraction = 0;
        scalar maxI = 0;
        scalar maxEta = 0;
    };


private:

    // Private Data

        const volVectorField& U_;

        //- Name of the granular phase fraction ("" if unknown)
        word alphaName_;

        //- Density of the ambient fluid used if the dictionary has none
        scalar rhoAmbientDefault_;

        //- Keywords of the dictionary that its owner reads
        wordList ownerKeywords_;

        //- Keywords of the dictionary that the selected models do not read
        wordList unused_;

        autoPtr<frictionLaw> frictionLaw_;
        autoPtr<regularisation> regularisation_;

        scalar d_;
        scalar rhoS_;
        scalar phi_;
        scalar pMin_;
        scalar etaMax_;
        scalar rhoAmbient_;
        scalar pAmbient_;
        word pName_;
        word ghName_;

        volScalarField pGrain_;

        //- Velocity gradient of the last update, shared with etaFace() and
        //  the solver's explicit stress so that it is computed once
        volTensorField gradU_;

        volScalarField gammaDot_;
        volScalarField I_;
        volScalarField muI_;
        volScalarField eta_;
        volScalarField yielded_;

        statistics stats_;


    // Private Member Functions

        //- The pointwise rheology on one set of values
        void evaluate
        (
            const scalarField& gammaDot,
            const scalarField& pGrain,
            scalarField& I,
            scalarField& mu,
            scalarField& eta,
            scalarField& yielded
        ) const;

        //- pGrain from the solver's pressure, if it exists
        void updateGrainPressure();

        //- All fields from U and the current pGrain
        void update();

        //- Cell statistics of the current fields
        void updateStatistics();

        //- The strain rate sqrt(2) |symm(gradU)| of a velocity gradient
        static scalar strainRate(const tensor& gradU)
        {
            return sqrt(2.0)*mag(symm(gradU));
        }

        //- The strain rate of every value
        static void strainRate(const tensorField& gradU, scalarField& gammaDot);

        //- Make a registered scalar field (not written until read())
        static volScalarField makeField
        (
            const word& name,
            const fvMesh& mesh,
            const dimensionSet& dims,
            const scalar value
        );


public:

    //- Runtime type information
    ClassName("granularRheology");


    // Static Data

        //- Bound of the inertial number, so that mu(I) and eta stay finite
        //  where the pressure floor vanishes
        static constexpr scalar IMax = 1e100;


    // Constructors

        //- Construct from the rheology dictionary and the velocity.
        //  alphaName: the granular phase fraction, for statistics;
        //  rhoAmbient: density of the ambient fluid unless the
        //  dictionary gives rhoAmbient; ownerKeywords: keywords of the
        //  dictionary read by its owner (a phase dictionary holding the
        //  coefficients), allowed beside the rheology's
        granularRheology
        (
            const dictionary& dict,
            const volVectorField& U,
            const word& alphaName,
            const scalar rhoAmbient,
            const wordList& ownerKeywords = wordList()
        );

        //- No copy construct
        granularRheology(const granularRheology&) = delete;

        //- No copy assignment
        void operator=(const granularRheology&) = delete;


    //- Destructor
    virtual ~granularRheology() = default;


    // Member Functions

        //- The keywords this class reads (without those of the models)
        static wordList keywords();


        // Access

            const frictionLaw& law() const
            {
                return *frictionLaw_;
            }

            const regularisation& regularisationModel() const
            {
                return *regularisation_;
            }

            scalar grainDiameter() const { return d_; }
            scalar grainDensity() const { return rhoS_; }
            scalar solidFraction() const { return phi_; }
            scalar pMin() const { return pMin_; }
            scalar etaMax() const { return etaMax_; }
            scalar rhoAmbient() const { return rhoAmbient_; }

            //- Bulk density of the granular phase, phi rhoS
            scalar bulkDensity() const
            {
                return phi_*rhoS_;
            }

            const volScalarField& pGrain() const { return pGrain_; }
            const volScalarField& gammaDot() const { return gammaDot_; }

            //- grad(U) of the last correct() (scheme grad(U))
            const volTensorField& gradU() const { return gradU_; }
            const volScalarField& I() const { return I_; }
            const volScalarField& muI() const { return muI_; }
            const volScalarField& yielded() const { return yielded_; }

            //- Dynamic viscosity of the granular phase [Pa s]
            const volScalarField& eta() const { return eta_; }

            //- Kinematic viscosity of the granular phase, eta/(phi rhoS)
            tmp<volScalarField> nu() const;

            //- Viscosity on the faces [Pa s], the same law evaluated with the
            //  face strain rate and the interpolated pGrain. The face
            //  velocity gradient is the interpolated cell gradient with its
            //  normal part replaced by the difference across the face, so
            //  that the stress a face carries follows mu(I) p of that face:
            //  interpolating cell viscosities instead overestimates it where
            //  eta varies steeply (near a yield surface, at a free surface).
            //  Uses the velocity gradient of the last correct(), interpolated
            //  linearly, and the corrected snGrad's non-orthogonal part from
            //  the same gradient.
            tmp<surfaceScalarField> etaFace() const;

            //- Its values on a patch
            tmp<scalarField> nu(const label patchi) const;

            const statistics& stats() const { return stats_; }

            //- The keywords of the dictionary no selected model reads
            const wordList& unusedKeywords() const { return unused_; }


        // Evaluation

            //- Update all fields from U and the solver's pressure
            void correct();

            //- Update all fields from U and the given pGrain (before
            //  clipping at pMin)
            void correct(const volScalarField& pGrainUnclipped);


        // IO

            //- Re-read the dictionary: coefficients, law and regularisation
            bool read(const dictionary& dict);

            //- Describe the model on the log
            void writeSummary(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
