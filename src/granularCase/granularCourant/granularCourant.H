/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::granularCourant

Description
    The Courant numbers of a step, Co = 0.5 dt sum|phi|/V of each cell, split
    by the cells' phase and used to set the next time step.

    Three kinds of cells, by the granular phase fraction alpha:
    - grains: alpha > 0.99;
    - interface: 0.01 <= alpha <= 0.99 (interFoam's nearInterface cells);
    - ambient: alpha < 0.01 (the air).
    For each, the largest Co and where it is (the cell centre) go to the log
    and, one line a step, to
    postProcessing/granularDiagnostics/<startTime>/courant.dat, with what set
    the step: a kind of cells, growth (the rise damped, see below), or
    maxDeltaT. interFoam's "Courant Number", "Interface Courant Number" and
    "deltaT =" lines are printed as interFoam prints them (PyFoam reads
    them), the cause on a line "deltaT set by" after the last.

    Which cells the Courant limit maxCo (controlDict) applies to is
    courantCells (constant/granularProperties):
    - all (default): every cell, as interFoam does; the interface cells are
      also held to maxAlphaCo;
    - granular: the grains and the interface (alpha >= 0.01), held to maxCo
      and maxAlphaCo, and the ambient to its own, larger bound maxAmbientCo.
      In a collapse or a chute the air over the grains is pushed faster
      than the grains move and sets many of the steps with 'all'. The
      interface moves with the grains and keeps its Courant bound; the
      traces of grains below alpha 0.01 in the faster air stay bounded with
      the semi-implicit MULES (MULESCorr yes: an implicit upwind predictor)
      and the air's momentum is implicit (Euler), but they are carried
      further per step: over a collapsing column they left through the open
      top. maxAmbientCo bounds the air's transport error, which feeds back
      on the grains through the interface. The air's velocity stays
      bounded only if the pressure correctors (PIMPLE nCorrectors) converge
      its coupling to the pressure, which for a phase a thousand times
      lighter than the grains takes more of them the larger its Courant
      number: over a chute's surface, with two, it grew with the Courant
      number it was allowed; with four it stays near the grains'. The
      tutorials keep 'all' (doc/validation.md, "Speed").

    The step follows interFoam's rule (setDeltaT.H): the factor
    min(limit/Co) over the limits, a rise damped to 1 + 0.1 factor and at
    most 1.2, a fall at once, then maxDeltaT; then adjusted to reach the
    write times (writeTimeStep: OpenFOAM's rule, counted so that a restart
    takes the steps of the run it resumes).

    What it leaves out: the viscous (diffusion) number nu dt/dx^2 of the
    granular phase, which the implicit viscous stress does not need (see the
    solver's Description).

    Test: validation/tests/library/test_time_step.py (the log and courant.dat name
    the cells that set the step and the step follows the limits exactly;
    the granular limit keeps a collapse's front and height within 1 %; the
    chute's air stays bounded under a large maxAmbientCo with the
    tutorial's four pressure correctors, and runs away with two).

Usage
    constant/granularProperties:
    \verbatim
    courantCells    granular;   // all (default) or granular
    maxAmbientCo    2;          // the ambient's bound with granular, (0, 20]
    \endverbatim
    In the time loop, before the step is set:
    \verbatim
    courant.update();
    courant.setDeltaT(adjustTimeStep, maxCo, maxAlphaCo, maxDeltaT);
    \endverbatim

SourceFiles
    granularCourant.C

\*---------------------------------------------------------------------------*/

#ifndef granularCourant_H
#define granularCourant_H

#include "volFields.H"
#include "surfaceFields.H"
#include "Enum.H"
#include "FixedList.H"
#include "OFstream.H"
#include "autoPtr.H"
#include "writeTimeStep.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class granularCourant Declaration
\*---------------------------------------------------------------------------*/

class granularCourant
{
public:

    // Public Data Types

        //- The cells the Courant limit maxCo applies to
        enum class cellSelection
        {
            all,
            granular
        };

        //- Their names in granularProperties
        static const Enum<cellSelection> cellSelectionNames;

        //- The kinds of cells
        enum cellKind : label
        {
            grains = 0,
            interface = 1,
            ambient = 2
        };

        //- Their names on the log and in courant.dat
        static const FixedList<word, 3> cellKindNames;

        //- The phase fraction bounds of the interface cells (interFoam's)
        static constexpr scalar interfaceLow = 0.01;
        static constexpr scalar interfaceHigh = 0.99;


private:

    // Private Data

        const fvMesh& mesh_;

        const volScalarField& alpha1_;

        const surfaceScalarField& phi_;

        const cellSelection selection_;

        //- The ambient cells' bound with granular selection
        const scalar maxAmbientCo_;

        //- interFoam's: largest and mean Co of every cell
        scalar CoNum_;
        scalar meanCoNum_;

        //- interFoam's: largest and mean Co of the interface cells
        scalar alphaCoNum_;
        scalar meanAlphaCoNum_;

        //- Largest Co of each kind of cell (0 where none) and where
        FixedList<scalar, 3> kindCo_;
        FixedList<point, 3> kindWhere_;

        //- courant.dat (master only)
        autoPtr<OFstream> file_;

        //- The step adjusted to the write and output times
        writeTimeStep steps_;


public:

    // Constructors

        //- Construct for the granular phase fraction and the volume flux
        granularCourant
        (
            const volScalarField& alpha1,
            const surfaceScalarField& phi,
            const cellSelection selection,
            const scalar maxAmbientCo
        );

        //- No copy construct
        granularCourant(const granularCourant&) = delete;

        //- No copy assignment
        void operator=(const granularCourant&) = delete;


    // Member Functions

        //- The Courant numbers of the current phi and time step, printed
        void update();

        //- interFoam's largest Co of every cell (after update)
        scalar CoNum() const noexcept
        {
            return CoNum_;
        }

        //- Largest Co of one kind of cell (after update)
        scalar kindCo(const cellKind kind) const
        {
            return kindCo_[kind];
        }

        //- The next time step from the limits (if adjust), and a line of
        //- courant.dat
        void setDeltaT
        (
            const bool adjust,
            const scalar maxCo,
            const scalar maxAlphaCo,
            const scalar maxDeltaT
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
