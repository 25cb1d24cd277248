/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::functionObjects::granularDiagnostics

Group
    grpFieldFunctionObjects

Description
    The time history of the granular phase alpha of a two-phase VOF run with
    a granularRheology, every time step:
    - postProcessing/<name>/<startTime>/granularDiagnostics.dat: the granular
      volume V = sum(alpha V_c), its kinetic energy
      E = 1/2 rho_g sum(alpha |U|^2 V_c), the largest |U| of the cells with
      alpha >= 0.5, the fractions of those cells that are yielded, capped at
      etaMax and floored at pMin, the largest I (the rheology's statistics),
      the time step, and the fractions of them that are not capped and
      whose I lies below, and above, the rheology's well-posed interval
      (granularRheology::wellPosedRange(); Barker, Schaeffer, Bohorquez &
      Gray, JFM 2015; every cell counts as above for a law well posed at no
      I); the log gives the same with the relative change of V since the
      start, and warns once when more than 1 % of the cells are outside
      that interval, naming the law and the interval;
    - patchFluxes.dat beside it: the granular volume flux sum(alphaPhi) out
      through each open patch (not wall, coupled, empty, symmetry or
      wedge), negative inwards, from the MULES flux of the step
      (alphaPhi0.<phase>): an inflow-outflow case is steady when they
      balance;
    - the field wallShearStress, on every wall, the tangential part of
      tau_w = -mu snGrad(U) [Pa] with mu the mixture viscosity (the solver's
      registered mu where it has one, whose wall values are those of its
      wall flux): updated every step, so that fieldAverage can average it,
      and written at the write times. OpenFOAM's wallShearStress function
      object needs a turbulence model and another viscosity.

    granularInterFoam runs it itself, every step after the last corrector and
    before the fields are written: its controlDict must not list it too.
    Another VOF solver with the muI viscosity model (stock interFoam) runs
    it from its controlDict; it then executes after the fields of the step
    are written, and writes wallShearStress itself.

    The series restart without loss (seriesFile): a run started from a time
    whose folder already holds a series writes <file>_<time>.dat beside it.

Usage
    system/controlDict of stock interFoam (granularInterFoam needs nothing):
    \verbatim
    functions
    {
        granularDiagnostics
        {
            type        granularDiagnostics;
            libs        (granularCase);
            alpha       alpha.grains;   // default: alpha.<first phase>
        }
    }
    \endverbatim

See also
    Foam::granularRheology
    Foam::seriesFile
    Foam::functionObjects::fieldAverage

SourceFiles
    granularDiagnostics.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_granularDiagnostics_H
#define functionObjects_granularDiagnostics_H

#include "fvMeshFunctionObject.H"
#include "volFields.H"
#include "OFstream.H"
#include "labelList.H"
#include "Pair.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                     Class granularDiagnostics Declaration
\*---------------------------------------------------------------------------*/

class granularDiagnostics
:
    public fvMeshFunctionObject
{
    // Private Data

        //- The granular phase fraction
        word alphaName_;

        //- The granular volume at the start
        scalar volume0_;

        //- The rheology's well-posed interval of I
        Pair<scalar> wellPosed_;

        //- Whether the log has warned of ill-posed cells
        bool illPosedWarned_;

        //- The patches the fluxes are written for
        labelList openPatches_;

        autoPtr<OFstream> diagnosticsFile_;
        autoPtr<OFstream> fluxesFile_;

        //- The shear stress on the walls (zero elsewhere)
        volVectorField wallShearStress_;


    // Private Member Functions

        //- The open patches of the mesh
        labelList openPatches() const;

        //- Open the series and write their headers (master)
        void openFiles();

        //- The volume, kinetic energy and largest |U| of the granular phase
        void writeDiagnostics();

        //- The fluxes through the open patches
        void writeFluxes();

        //- The wall shear stress of the current fields
        void updateWallShearStress();

        //- No copy construct
        granularDiagnostics(const granularDiagnostics&) = delete;

        //- No copy assignment
        void operator=(const granularDiagnostics&) = delete;


public:

    //- Share of the counted cells outside the well-posed range above which
    //  the log warns, once
    static const scalar illPosedWarning;


    //- Runtime type information
    TypeName("granularDiagnostics");


    // Constructors

        granularDiagnostics
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~granularDiagnostics() = default;


    // Member Functions

        //- Read alpha (checked keywords)
        virtual bool read(const dictionary& dict) override;

        //- The diagnostics of the current step: the series' lines, the log,
        //  wallShearStress
        virtual bool execute() override;

        //- wallShearStress, at the write times
        virtual bool write() override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
