/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "slopeDriving.H"
#include "granularInput.H"
#include "coupledPolyPatch.H"
#include "cyclicPolyPatch.H"
#include "processorPolyPatch.H"
#include "processorCyclicPolyPatch.H"
#include "OStringStream.H"
#include "ops.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- Relative tolerance of the alignment tests: far below any slope a layer
//  is run at, far above the rounding of a direction written with six digits
static const scalar alignTol = 1e-5;

//- A vector as text, "(x y z)"
static string text(const vector& v)
{
    OStringStream os;
    os << v;
    return os.str();
}

//- The separation of the half pp of a coupled pair, in the orientation of
//  the owner half (from its faces to the neighbour's), or zero if pp is not
//  translational or has no separation on this processor
static vector ownerSeparation(const coupledPolyPatch& pp)
{
    if (!pp.separated() || pp.separation().empty())
    {
        return Zero;
    }
    return pp.owner() ? pp.separation()[0] : -pp.separation()[0];
}


//- The translational cyclic pairs of the mesh: their patch names and unit
//  separations. In a decomposed mesh the faces of a pair whose cells are
//  on two processors are on processorCyclic patches, which refer to the
//  pair's halves: a processor may hold none of the faces of the cyclic
//  patches themselves, and a pair split along its separation has all its
//  faces on processorCyclic patches.
static void periodicPairs
(
    const polyMesh& mesh,
    DynamicList<string>& names,
    DynamicList<vector>& directions
)
{
    const polyBoundaryMesh& patches = mesh.boundaryMesh();

    for (const polyPatch& pp : patches)
    {
        // Processor patches are last and differ between processors: every
        // processor has the other patches, in the same order, so that each
        // reduce below is made by all of them
        if (!isA<coupledPolyPatch>(pp) || isA<processorPolyPatch>(pp))
        {
            continue;
        }

        const coupledPolyPatch& cpp = refCast<const coupledPolyPatch>(pp);
        if (!cpp.owner())
        {
            continue;
        }

        const label neighbID =
            isA<cyclicPolyPatch>(pp)
          ? refCast<const cyclicPolyPatch>(pp).neighbPatchID()
          : -1;

        // From the faces of the pair on this processor: its own, else
        // those of a processorCyclic patch referring to either half (which
        // sets the transformation of that half from its faces)
        vector s(cpp.size() ? ownerSeparation(cpp) : vector(Zero));
        for (const polyPatch& other : patches)
        {
            if (mag(s) > VSMALL)
            {
                break;
            }
            if (other.size() && isA<processorCyclicPolyPatch>(other))
            {
                const processorCyclicPolyPatch& ppp =
                    refCast<const processorCyclicPolyPatch>(other);
                const label referID = ppp.referPatchID();
                if (referID == pp.index() || referID == neighbID)
                {
                    s = ownerSeparation(ppp.referPatch());
                }
            }
        }
        reduce(s, maxMagSqrOp<vector>());

        if (mag(s) > VSMALL)
        {
            // Rounding of the face centres, kept out of the messages
            s /= mag(s);
            for (direction i = 0; i < vector::nComponents; ++i)
            {
                if (mag(s[i]) < 1e-12)
                {
                    s[i] = 0;
                }
            }

            string name(pp.name());
            if (neighbID >= 0)
            {
                name += " and " + patches[neighbID].name();
            }
            names.append(name);
            directions.append(s/mag(s));
        }
    }
}

} // End namespace Foam


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slopeDriving::check
(
    const granularControls& controls,
    const polyMesh& mesh,
    const vector& g
)
{
    const dictionary& dict = controls.dict();

    DynamicList<string> names;
    DynamicList<vector> directions;
    periodicPairs(mesh, names, directions);

    // Every processor has the same (reduced) pairs: the master reports, as
    // the other processors know the dictionary only as the stream it was
    // sent on; its FatalIOError aborts them
    if (!Pstream::master())
    {
        return;
    }

    if (controls.hasSlopeDriving())
    {
        const dictionary& slopeDict = controls.slopeDrivingDict();
        const vector& dir = controls.slopeDirection();

        if (directions.empty())
        {
            granularInput::fail
            (
                dict, "slopeDriving",
                "slopeDriving is for layers periodic along the slope, and the"
                " mesh has no translational cyclic patch pair: remove"
                " slopeDriving (the full gravity then drives the flow) or"
                " make the mesh periodic along " + text(dir)
            );
        }

        // The part of dir outside the span of the separations
        vector outside(dir);
        DynamicList<vector> basis;
        for (const vector& s : directions)
        {
            vector e(s);
            for (const vector& b : basis)
            {
                e -= (e & b)*b;
            }
            if (mag(e) > alignTol)
            {
                basis.append(e/mag(e));
                outside -= (outside & basis.last())*basis.last();
            }
        }

        if (mag(outside) > alignTol)
        {
            OStringStream pairs;
            forAll(names, i)
            {
                pairs
                    << nl << "        cyclic " << names[i].c_str()
                    << ", along " << directions[i];
            }
            const vector along(dir - outside);
            granularInput::fail
            (
                slopeDict, "direction",
                "keyword 'direction' of slopeDriving, along " + text(dir)
              + ", is not along the periodic direction of the mesh:"
              + pairs.str()
              + "\n    The body force would push the layer into its walls."
                " Use the along-slope direction of the cyclic pair, e.g."
                " direction "
              + text(mag(along) > alignTol ? along/mag(along) : directions[0])
              + ";"
            );
        }
    }

    const vector gSlope
    (
        controls.hasSlopeDriving()
      ? (g & controls.slopeDirection())*controls.slopeDirection()
      : vector(Zero)
    );
    const vector gHydrostatic(g - gSlope);

    forAll(directions, i)
    {
        const scalar along = gHydrostatic & directions[i];

        if (mag(along) <= alignTol*mag(g))
        {
            continue;
        }

        if (!controls.hasSlopeDriving())
        {
            FatalIOErrorInFunction(dict)
                << "The mesh is periodic along " << directions[i]
                << " (cyclic patches " << names[i].c_str() << ") and gravity "
                << g << " has a component " << along << " m/s2 along it,"
                << " but " << dict.name() << " has no slopeDriving: the"
                << " periodic p_rgh would take up that weight and the layer"
                << " would not flow." << nl
                << "    Add to " << dict.name() << ':' << nl << nl
                << "    slopeDriving" << nl
                << "    {" << nl
                << "        direction       "
                << (along > 0 ? directions[i] : -directions[i]) << ';' << nl
                << "    }" << nl
                << exit(FatalIOError);
        }

        granularInput::fail
        (
            controls.slopeDrivingDict(), "direction",
            "keyword 'direction' " + text(controls.slopeDirection())
          + " of slopeDriving leaves a component " + Foam::name(along)
          + " m/s2 of gravity along the periodic direction "
          + text(directions[i]) + " (cyclic " + names[i]
          + "), which the periodic p_rgh would take up: the driving direction"
            " must carry all the gravity along the periodic directions"
        );
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slopeDriving::slopeDriving
(
    const granularControls& controls,
    const polyMesh& mesh,
    const dimensionedVector& g
)
:
    gSlope_("gSlope", g.dimensions(), Zero)
{
    check(controls, mesh, g.value());

    if (controls.hasSlopeDriving())
    {
        const vector& dir = controls.slopeDirection();
        gSlope_.value() = (g.value() & dir)*dir;
    }
}


// ************************************************************************* //
