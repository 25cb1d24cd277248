/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::slopeDriving

Description
    The split of gravity of a layer periodic along the slope: the part along
    slopeDriving's direction drives the flow as the body force
    (rho - rhoAmbient) gSlope, the rest is hydrostatic (in gh and p_rgh),
    and the split checked against the mesh's periodicity.

    Across a translational cyclic pair p_rgh is periodic, so that a
    component of the hydrostatic gravity along its separation is taken up by
    a pressure jump: the layer stays at rest (a zero flow, not an error, if
    nothing said so). Hence a FatalIOError naming granularProperties:
    - a cyclic pair whose separation has a component of g along it and no
      slopeDriving (the message gives the entry to add);
    - a slopeDriving direction not in the span of the cyclic separations
      (the body force would push the layer into its walls, and the
      pressure equation fails with a continuity error), or that leaves a
      component of the hydrostatic gravity along a separation;
    - a slopeDriving where the mesh has no translational cyclic pair (the
      full gravity drives a non-periodic domain).

    In a decomposed mesh a pair is found from the faces of every processor,
    those of its processorCyclic patches included (all its faces, where the
    mesh is split along the separation).

Usage
    \verbatim
    const granularControls controls(granularProperties);
    const slopeDriving driving(controls, mesh, g);
    const dimensionedVector gHydrostatic(g - driving.gSlope());
    \endverbatim

SourceFiles
    slopeDriving.C

\*---------------------------------------------------------------------------*/

#ifndef slopeDriving_H
#define slopeDriving_H

#include "granularControls.H"
#include "polyMesh.H"
#include "dimensionedVector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class slopeDriving Declaration
\*---------------------------------------------------------------------------*/

class slopeDriving
{
    // Private Data

        //- The driving part of g (zero without slopeDriving)
        dimensionedVector gSlope_;


    // Private Member Functions

        //- Check the split of g against the translational cyclic pairs
        static void check
        (
            const granularControls& controls,
            const polyMesh& mesh,
            const vector& g
        );


public:

    // Constructors

        //- Split g as granularProperties says, checked against the mesh
        slopeDriving
        (
            const granularControls& controls,
            const polyMesh& mesh,
            const dimensionedVector& g
        );


    // Member Functions

        //- The driving part of g
        const dimensionedVector& gSlope() const noexcept
        {
            return gSlope_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
