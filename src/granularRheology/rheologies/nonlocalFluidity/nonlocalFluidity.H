/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::granularRheologies::nonlocalFluidity

Description
    The nonlocal granular fluidity rheology (Kamrin & Koval, PRL 2012;
    Henann & Kamrin, PNAS 2013), in the dynamic form of Kamrin & Henann
    (Soft Matter 2015). The granular fluidity g = gammaDot/mu obeys
    \verbatim
        t0 dg/dt = A^2 d^2 laplacian(g) - (mus - mu) g
                 - b mu sqrt(rhoS d^2/pGrain) g^2
        eta      = min(pGrain/g, etaMax)
    \endverbatim
    with b = (mu2 - mus)/I0 of the JopPouliquen law. Its homogeneous steady
    state is the local fluidity g_loc = sqrt(pGrain/(rhoS d^2)) (mu - mus)/
    (b mu), the linear law mu = mus + b I; the diffusion adds the
    cooperative length xi = A d/sqrt|mu - mus|: layers thinner than
    h_stop = (pi/2) A d/sqrt(tan(theta) - mus) stop (g = 0 at the base, no
    flux at the surface), and zones below yield creep next to flowing ones,
    g ~ exp(-z/xi).

    localFluidity JopPouliquen takes instead the local law of the selected
    JopPouliquen friction law (Dunatunga & Kamrin, JFM 2022): the sink is
    mu (mu2 - mu)/I0 sqrt(rhoS d^2/pGrain) g^2, whose homogeneous steady
    state is mu = mus + (mu2 - mus) I/(I0 + I). With A = 0 it is localMuI.

    mu is the friction the momentum equation carries, |tau|/pGrain with
    tau = eta gammaDot: not mu(I). With eta = pGrain/g this makes mu g =
    gammaDotR (the regularised rate), and the source terms are linear in g:
    \verbatim
        linear:        gammaDotR             - (mus + b I) g
        JopPouliquen:  gammaDotR (1 + I/I0)  - (mus + mu2 I/I0) g
    \endverbatim
    with I the inertial number of the current velocity. The equation is
    solved implicitly for g (fvScalarMatrix: the case's ddt scheme, Euler in
    the tutorials; implicit Laplacian, implicit sink), once in each call of correct() of a
    new time step (each PIMPLE outer corrector), after the strain rate and
    pGrain of that corrector. The viscosity cap is the floor g >= pGrain/
    etaMax applied after each solve: where the fluidity would fall below it,
    the capped viscosity's creep carries the stress, and there too mu g is
    gammaDot. The form multiplies the published static equation
    laplacian(g) = (g - g_loc)/xi^2 through by xi^2 so that xi, which
    diverges at mu = mus, never appears: this is the cap of xi near mus of
    the published implementations, without a cap value. pMin keeps I finite
    as pGrain -> 0.

    The fluidity diffuses only between granular cells (alpha >= 0.5 on both
    sides of a face, and on the grains' side of a boundary face): the free
    surface is a surface of zero flux, and in the ambient fluid g is its
    local value. Without a phase fraction (a single-phase case) it diffuses
    everywhere.

    The fluidity is the field 'fluidity' (0/fluidity), not 'g': the
    gravitational acceleration constant/g is the object 'g' of the same
    registry. Its boundary conditions are the user's; the tutorials' default
    is g = 0 (fixedValue) on walls and the rough base, which is what makes
    h_stop, and zeroGradient elsewhere (atmosphere, outlets). The field must
    exist, have dimensions [1/s] and hold finite values >= 0.

    The face viscosity (etaFace) is the local law's on the face (as
    localMuI: face strain rate, interpolated pGrain) times the nonlocal
    factor g_loc/g interpolated from the cells (on a wall, the wall cell's),
    capped at etaMax: where the fluidity is local (A = 0, or a homogeneous
    flow) it is localMuI's. Its face stress does not follow the face strain
    rate where the fluidity is at the cap's floor or nonlocal (the factor
    holds the cells' strain rates): there an odd-even velocity mode is
    weakly damped, and the friction carried (muI) alternates from cell to
    cell in stopped layers and near the free surface of thin ones (the
    other face viscosities tried: doc/models.md).

    The time step: the fluidity and the velocity are coupled through the
    strain rate of the last corrector, which at steps above t0 oscillated
    near h_stop and at the start of thin layers; maxDeltaT() returns t0,
    which granularInterFoam takes as a bound of its adjustable time step
    (with a fixed one it warns; near h_stop, t0/4 is safer: set maxDeltaT).

    dg/dt is the material rate: the fluidity is advected with the solver's
    volumetric flux 'phi' (scheme div(phi,fluidity) in fvSchemes; upwind in
    the tutorials, which keeps g >= 0), as U.grad(g) = div(phi g) -
    g div(phi). In the parallel steady flows validated here it vanishes.

    What it leaves out: the fluidity has no inertia of its own beyond the
    relaxation time t0, which is numerical (results of steady and slow
    flows do not depend on it, see doc/validation.md); the sink is that of
    the linear (or Jop-Pouliquen) law, whatever the frictionLaw's other
    models; the solid fraction is constant (no dilatancy).

    Tests: validation/tests/library/test_nonlocal.py (homogeneous shear, the A -> 0
    limit, h_stop, creep, the heap flow's tail).

Usage
    In the granular phase's muICoeffs (see granularRheology):
    \verbatim
        rheology        nonlocalFluidity;
        frictionLaw     JopPouliquen;   // required: mus, mu2, I0 give b
        mus             0.3819;         // Henann & Kamrin (PNAS 2013)
        mu2             0.6435;         // glass beads: b = 0.9377
        I0              0.279;
        A               0.48;           // nonlocal amplitude [-], [0, 100]
        t0              1e-3;           // relaxation time [s], (0, 1e6]
        localFluidity   linear;         // or JopPouliquen
    \endverbatim
    and the field 0/fluidity [1/s], e.g.
    \verbatim
        dimensions      [0 0 -1 0 0 0 0];
        internalField   uniform 0;
        boundaryField
        {
            base        { type fixedValue; value uniform 0; }
            atmosphere  { type zeroGradient; }
        }
    \endverbatim
    a solver for 'fluidity' in system/fvSolution (the advection makes the
    matrix asymmetric: smoothSolver with the DILU smoother, or PBiCGStab) and
    div(phi,fluidity) in system/fvSchemes (e.g. Gauss upwind).

SourceFiles
    nonlocalFluidity.C

\*---------------------------------------------------------------------------*/

#ifndef granularRheologies_nonlocalFluidity_H
#define granularRheologies_nonlocalFluidity_H

#include "granularRheology.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace granularRheologies
{

/*---------------------------------------------------------------------------*\
                      Class nonlocalFluidity Declaration
\*---------------------------------------------------------------------------*/

class nonlocalFluidity
:
    public granularRheology
{
public:

    //- The local law whose fluidity is the homogeneous steady state
    enum class localFluidityType
    {
        linear,
        JopPouliquen
    };

    static const Enum<localFluidityType> localFluidityTypeNames;

    //- The name of the fluidity field (0/fluidity: 'g' is gravity)
    static const word fieldName;


private:

    // Private Data

        localFluidityType localFluidity_;

        //- Nonlocal amplitude
        scalar A_;

        //- Relaxation time [s]
        scalar t0_;

        // Of the JopPouliquen friction law
        scalar mus_;
        scalar mu2_;
        scalar I0_;

        //- (mu2 - mus)/I0
        scalar b_;

        //- The granular fluidity [1/s]
        volScalarField g_;

        //- The nonlocal factor g_loc/g of the last update (cells; on walls
        //  the wall cells'), which etaFace() interpolates
        volScalarField ratio_;

        //- Time index of the construction: g is solved in every correct()
        //  of a later time index (each outer corrector), not on
        //  construction, which sees the fluidity read
        label constructionTimeIndex_;

        //- Fluidity equation solves so far (for the tests and the log)
        label nSolves_;


    // Private Member Functions

        //- The fluidity's IOobject, its file checked to exist
        static IOobject fluidityIO(const fvMesh& mesh);

        //- Check the fluidity field read: dimensions, finite values >= 0
        void checkFluidity() const;

        //- The coefficients P and Q of the source P gammaDotR - Q g
        inline void sourceCoeffs
        (
            const scalar I,
            scalar& P,
            scalar& Q
        ) const;

        //- g, or the cap's floor pGrain/etaMax where g is below it (also a
        //  boundary value: g = 0 on a wall), kept away from zero where the
        //  pressure is; a NaN g is kept NaN
        scalar cappedFluidity(const scalar g, const scalar pGrain) const
        {
            const scalar floor = max(pGrain/etaMax_, ROOTVSMALL);
            return (std::isnan(g) || g > floor) ? g : floor;
        }

        //- The local fluidity gammaDotR P/Q
        scalarField localFluidity
        (
            const scalarField& gammaDotR,
            const scalarField& I
        ) const;

        //- Advance g over the time step
        void solveFluidity
        (
            const scalarField& gammaDotR,
            const scalarField& I
        );

        //- eta, muI and yielded of one set of values from g
        void evaluate
        (
            const scalarField& gammaDot,
            const scalarField& pGrain,
            const scalarField& g,
            scalarField& mu,
            scalarField& eta,
            scalarField& yielded
        ) const;

        //- The face diffusivity A^2 d^2 between granular cells
        tmp<surfaceScalarField> diffusivity() const;


protected:

    // Protected Member Functions

        virtual void correctViscosity() override;

        virtual void readModel(const dictionary& dict) override;

        virtual void writeModelSummary(Ostream& os) const override;


public:

    //- Runtime type information
    TypeName("nonlocalFluidity");


    // Constructors

        nonlocalFluidity
        (
            const dictionary& dict,
            const volVectorField& U,
            const word& alphaName,
            const scalar rhoAmbient,
            const wordList& ownerKeywords
        );


    //- Destructor
    virtual ~nonlocalFluidity() = default;


    // Member Functions

        //- The coefficients A and t0: keyword, meaning, dimensions, range
        static const granularInput::coefficientList& coefficients();

        //- The word keywords, each with its allowed words: localFluidity
        static HashTable<wordList> options();

        //- The fluidity's solver entries: fluidity and fluidityFinal
        static wordList solvedFields();

        const volScalarField& fluidity() const
        {
            return g_;
        }

        scalar A() const { return A_; }
        scalar t0() const { return t0_; }
        scalar b() const { return b_; }

        virtual tmp<surfaceScalarField> etaFace() const override;

        //- Every I when A > 0: a short wave of the fluidity decays at the
        //  rate A^2 d^2 k^2/t0 of its diffusion, so that the stress of the
        //  wave is p/g times its strain rate, a Newtonian response (the
        //  linearisation of Barker et al., JFM 2015, with this stress);
        //  with A = 0 the friction law's
        virtual Pair<scalar> wellPosedRange() const override;

        //- The relaxation time t0: steps above it oscillated
        virtual scalar maxDeltaT() const override
        {
            return t0_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granularRheologies
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
