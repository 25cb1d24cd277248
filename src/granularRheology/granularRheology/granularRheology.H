/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::granularRheology

Description
    Abstract base of the run-time-selectable granular rheologies: the
    viscoplastic laws of dense granular flows evaluated on a mesh. It owns
    what every rheology shares: the pressure the grains feel (pGrain), the
    velocity gradient, the strain rate, the friction law and regularisation,
    the inertial number I, the friction coefficient muI carried, the
    viscosity eta, the Drucker-Prager indicator yielded, the face viscosity
    interface and the statistics. A rheology says how eta follows from them:
    \verbatim
        localMuI            eta = min(mu(I) pGrain/gammaDotR, etaMax), the
                            local mu(I) law (GDR MiDi 2004; Jop, Forterre &
                            Pouliquen, Nature 2006)
        nonlocalFluidity    eta = min(pGrain/g, etaMax) with the granular
                            fluidity g of a diffusion-reaction equation
                            (Kamrin & Koval, PRL 2012; Kamrin & Henann, Soft
                            Matter 2015)
    \endverbatim
    Adding a rheology is one new file pair deriving from this class.

    What they share, from the velocity U and pGrain:
    \verbatim
        gammaDot  = sqrt(2) |symm(grad U)|      (= |du/dz| in simple shear)
        gammaDotR = max(regularisation(gammaDot), ROOTVSMALL)
        I         = min(gammaDotR d/sqrt(pGrain/rhoS), IMax)
        nu        = eta/(phi rhoS)                        [m2/s]
        muI       = eta gammaDot/pGrain (the rheology's friction carried)
        yielded   = 1 where eta gammaDot >= mus pGrain (Drucker-Prager), else 0
    \endverbatim
    with d the grain diameter, rhoS the grain material density and phi the
    solid fraction, so that phi rhoS is the bulk density of the granular
    phase: I uses rhoS, the kinematic viscosity the bulk density. (For
    localMuI, muI is mu(I) itself, as it has always been written.)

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

    The keyword 'rheology' selects the rheology; without it the rheology is
    localMuI, as before the family existed (the log says which is used).
    The dictionary may hold only the keywords of this class, of the selected
    rheology, friction law and regularisation, and those of the other
    rheologies, laws and regularisations (the tutorials pass all of them
    through: they are listed once on the log as unused, and their values
    must lie in the ranges their own models give them); any other keyword
    is an error naming the closest known one.

    The fields pGrain, gammaDot, I, muI, eta and yielded are registered and
    written with the solver's fields when writeFields is on (default).

Usage
    In the granular phase of constant/transportProperties (stock interFoam
    with the muI viscosityModel, or granularInterFoam):
    \verbatim
    muICoeffs
    {
        rheology        localMuI;       // or nonlocalFluidity (A, t0, ...)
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
#include "coefficientList.H"
#include "runTimeSelectionTables.H"
#include "HashTable.H"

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
        //- Fractions of them that are not capped at etaMax and whose I
        //  lies below, and above, the rheology's well-posed interval
        //  (wellPosedRange(); all above where it is empty): a capped cell
        //  is a Newtonian fluid of viscosity etaMax. Cells that the
        //  ChauchatMedale regularisation makes nearly Newtonian still count
        scalar illPosedLowFraction = 0;
        scalar illPosedHighFraction = 0;
        scalar maxI = 0;
        scalar maxEta = 0;
    };


private:

    // Private Data

        //- Density of the ambient fluid used if the dictionary has none
        scalar rhoAmbientDefault_;

        //- Keywords of the dictionary that its owner reads
        wordList ownerKeywords_;

        //- Keywords of the dictionary that the selected models do not read
        wordList unused_;

        //- Whether the rheology keyword was given (for the summary)
        bool rheologyGiven_;

        scalar rhoAmbient_;
        scalar pAmbient_;
        word pName_;
        word ghName_;

        statistics stats_;

        //- The well-posed interval of I, when read
        Pair<scalar> wellPosed_;


    // Private Member Functions

        //- pGrain from the solver's pressure, if it exists
        void updateGrainPressure();

        //- All fields from U and the current pGrain
        void update();

        //- Cell statistics of the current fields
        void updateStatistics();

        //- Strain rate of every value
        static void strainRate(const tensorField& gradU, scalarField& gammaDot);

        //- Make a registered scalar field (not written until read())
        static volScalarField makeField
        (
            const word& name,
            const fvMesh& mesh,
            const dimensionSet& dims,
            const scalar value
        );

        //- Read the coefficients every rheology shares and check the
        //  dictionary's keywords for the rheology modelType
        void readShared(const dictionary& dict, const word& modelType);


protected:

    // Protected Data

        const volVectorField& U_;

        //- Name of the granular phase fraction ("" if unknown)
        word alphaName_;

        autoPtr<frictionLaw> frictionLaw_;
        autoPtr<regularisation> regularisation_;

        scalar d_;
        scalar rhoS_;
        scalar phi_;
        scalar pMin_;
        scalar etaMax_;

        volScalarField pGrain_;

        //- Velocity gradient of the last update, shared with etaFace() and
        //  the solver's explicit stress so that it is computed once
        volTensorField gradU_;

        //- U's event number when gradU_ and gammaDot_ were computed (-1:
        //  never). interFoam's alpha equations correct the mixture after
        //  each alpha sub-step, U unchanged since the last momentum solve:
        //  its gradient and strain rate are then those of the last update
        label gradUEvent_;

        volScalarField gammaDot_;
        volScalarField I_;
        volScalarField muI_;
        volScalarField eta_;
        volScalarField yielded_;

        //- The viscosity of the wall flux on the patches of U whose
        //  condition is a cellViscosityWall (correctWallViscosity)
        mutable HashTable<scalarField, label, Hash<label>> wallViscosity_;

        //- The rheology's entry in the mesh's registry, by which the
        //  solver, wall conditions and function objects find it (lookup)
        autoPtr<regIOobject> registration_;


    // Protected Member Functions

        //- The strain rate sqrt(2) |symm(gradU)| of a velocity gradient
        static scalar strainRate(const tensor& gradU)
        {
            return sqrt(2.0)*mag(symm(gradU));
        }

        //- The regularised strain rate of gammaDot, kept away from zero so
        //  that eta is defined (and capped) in static zones for every
        //  regularisation, and the inertial number of it and pGrain,
        //  bounded at IMax; a NaN rate or pressure is kept NaN. The
        //  results are sized here.
        void rateAndInertialNumber
        (
            const scalarField& gammaDot,
            const scalarField& pGrain,
            scalarField& gammaDotR,
            scalarField& I
        ) const;

        //- The face values of the strain rate and of pGrain of the last
        //  update: the face velocity gradient is the linearly interpolated
        //  cell gradient with its normal part replaced by the corrected
        //  snGrad (the difference across the face plus the non-orthogonal
        //  correction from the same gradient); pGrain is interpolated
        //  linearly. Internal faces first, then each patch's.
        void faceStrainRateAndPressure
        (
            scalarField& gammaDotf,
            scalarField& pGrainf,
            List<scalarField>& gammaDotPatch,
            List<scalarField>& pGrainPatch
        ) const;

        //- The IOobject of a field for the rheology's own use: at the
        //  current time, neither read nor written, not registered
        static IOobject scratchIO(const word& name, const fvMesh& mesh)
        {
            return IOobject
            (
                name,
                mesh.time().timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            );
        }

        //- A face field of viscosity dimensions, zero, to be filled
        tmp<surfaceScalarField> newFaceViscosity() const;

        //- Set I, muI, eta and yielded (cells and patches) from gammaDot_
        //  and pGrain_ of this update; the rheology's own law
        virtual void correctViscosity() = 0;

        //- Read the rheology's own coefficients (after the shared ones)
        virtual void readModel(const dictionary& dict) = 0;

        //- Describe the rheology's own law on the log
        virtual void writeModelSummary(Ostream& os) const = 0;

        //- The keywords the rheology modelType reads beside the shared ones,
        //  appended to allowed, and those of the other rheologies to
        //  tolerated
        static void rheologyKeywords
        (
            const word& modelType,
            DynamicList<word>& allowed,
            DynamicList<word>& tolerated
        );

        //- Finish the construction of a rheology: its own coefficients, the
        //  summary and the first update. Called by each rheology's
        //  constructor, where its virtual functions are its own.
        void construct(const dictionary& dict);


public:

    //- Runtime type information
    TypeName("granularRheology");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            granularRheology,
            dictionary,
            (
                const dictionary& dict,
                const volVectorField& U,
                const word& alphaName,
                const scalar rhoAmbient,
                const wordList& ownerKeywords
            ),
            (dict, U, alphaName, rhoAmbient, ownerKeywords)
        );


    // Static Data

        //- Bound of the inertial number, so that mu(I) and eta stay finite
        //  where the pressure floor vanishes
        static constexpr scalar IMax = 1e100;

        //- The rheology used where the dictionary names none
        static const word defaultRheology;


    // Constructors

        //- Construct the shared part of the rheology modelType from the
        //  rheology dictionary and the velocity (see New)
        granularRheology
        (
            const word& modelType,
            const dictionary& dict,
            const volVectorField& U,
            const word& alphaName,
            const scalar rhoAmbient,
            const wordList& ownerKeywords
        );

        //- No copy construct
        granularRheology(const granularRheology&) = delete;

        //- No copy assignment
        void operator=(const granularRheology&) = delete;


    // Selectors

        //- The rheology named by the keyword 'rheology' of dict (localMuI
        //  without it), from the rheology dictionary and the velocity.
        //  alphaName: the granular phase fraction, for statistics;
        //  rhoAmbient: density of the ambient fluid unless the dictionary
        //  gives rhoAmbient; ownerKeywords: keywords of the dictionary read
        //  by its owner (a phase dictionary holding the coefficients),
        //  allowed beside the rheology's
        static autoPtr<granularRheology> New
        (
            const dictionary& dict,
            const volVectorField& U,
            const word& alphaName,
            const scalar rhoAmbient,
            const wordList& ownerKeywords = wordList()
        );


    //- Destructor
    virtual ~granularRheology();


    // Member Functions

        //- The rheology of the granular phase fraction alphaName in the
        //  registry of a mesh (the one rheology there if alphaName is
        //  empty): a FatalError naming those there if there is none
        static const granularRheology& lookup
        (
            const objectRegistry& db,
            const word& alphaName = word::null
        );

        //- The keywords this class reads (without those of the models)
        static wordList keywords();

        //- The word keywords of each rheology (beside its coefficients),
        //  each with its allowed words, registered by the rheologies'
        //  source files
        static HashTable<HashTable<wordList>>& optionsTable();

        //- The fields whose matrices each rheology solves (the entries
        //  system/fvSolution must give it), registered likewise
        static HashTable<wordList>& solvedFieldsTable();

        //- The scalar coefficients every rheology reads (the grains, the
        //  regularisation's floor and cap, the ambient fluid)
        static const granularInput::coefficientList& commonCoefficients();

        //- The scalar coefficients of each rheology, registered by the
        //  rheologies' source files (granularInput::addCoefficients)
        static HashTable<granularInput::coefficientList>& coefficientsTable();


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

            //- The face viscosity of the wall flux on the walls that take
            //  their cells' (U's conditions that are cellViscosityWall):
            //  set there from the cell viscosity mu, and kept for the
            //  conditions (wallViscosity)
            void correctWallViscosity
            (
                const volScalarField& mu,
                surfaceScalarField& muf
            ) const;

            //- The viscosity of the wall flux on patch patchi as the last
            //  correctWallViscosity set it: a FatalError if it did not
            const scalarField& wallViscosity(const label patchi) const;

            //- Whether correctWallViscosity has set the viscosity of patch
            //  patchi (not before the run's first momentum equation)
            bool hasWallViscosity(const label patchi) const
            {
                return wallViscosity_.found(patchi);
            }

            //- Viscosity on the faces [Pa s], the rheology's law evaluated
            //  with the face values of the last correct() (see each
            //  rheology): interpolating cell viscosities instead
            //  overestimates the stress a face carries where eta varies
            //  steeply (near a yield surface, at a free surface)
            virtual tmp<surfaceScalarField> etaFace() const = 0;

            //- Its values on a patch
            tmp<scalarField> nu(const label patchi) const;

            //- The interval of I where the rheology's equations of motion
            //  are well posed: the friction law's, where the linearised
            //  incompressible mu(I) equations damp every short wave (Barker,
            //  Schaeffer, Bohorquez & Gray, JFM 2015). A rheology that
            //  damps them otherwise widens it
            virtual Pair<scalar> wellPosedRange() const;

            //- The interval of wellPosedRange() as last read
            const Pair<scalar>& wellPosed() const { return wellPosed_; }

            //- Write "a < I < b" ("I > a", "every I" without an upper bound),
            //  or "no I" where the interval is empty (a law whose criterion
            //  is positive at every I)
            static Ostream& writeRange(Ostream& os, const Pair<scalar>& range);

            //- The largest time step the rheology's own dynamics allow
            //  (GREAT: none; nonlocalFluidity: its relaxation time t0),
            //  which granularInterFoam takes as a bound of its time step
            virtual scalar maxDeltaT() const
            {
                return GREAT;
            }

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
            virtual bool read(const dictionary& dict);

            //- Describe the model on the log
            void writeSummary(Ostream& os) const;
};


//- Registers the word keywords Type::options() and the solved fields
//  Type::solvedFields() of the rheology Type on loading of the library,
//  beside its addCoefficients object
template<class Type>
struct addRheologyDeclarations
{
    addRheologyDeclarations()
    {
        granularRheology::optionsTable().set(Type::typeName, Type::options());
        granularRheology::solvedFieldsTable().set
        (
            Type::typeName, Type::solvedFields()
        );
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
