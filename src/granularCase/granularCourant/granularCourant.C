/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "granularCourant.H"
#include "fvcSurfaceIntegrate.H"
#include "Tuple2.H"
#include "OSspecific.H"
#include "seriesFile.H"

// * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

const Foam::Enum<Foam::granularCourant::cellSelection>
Foam::granularCourant::cellSelectionNames
({
    { cellSelection::all, "all" },
    { cellSelection::granular, "granular" },
});


const Foam::FixedList<Foam::word, 3> Foam::granularCourant::cellKindNames
({
    "grains",
    "interface",
    "ambient"
});


// C++11: the bounds are bound to references (pos0 of a field expression)
constexpr Foam::scalar Foam::granularCourant::interfaceLow;
constexpr Foam::scalar Foam::granularCourant::interfaceHigh;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularCourant::granularCourant
(
    const volScalarField& alpha1,
    const surfaceScalarField& phi,
    const cellSelection selection,
    const scalar maxAmbientCo
)
:
    mesh_(alpha1.mesh()),
    alpha1_(alpha1),
    phi_(phi),
    selection_(selection),
    maxAmbientCo_(maxAmbientCo),
    CoNum_(0),
    meanCoNum_(0),
    alphaCoNum_(0),
    meanAlphaCoNum_(0),
    kindCo_(Zero),
    kindWhere_(Zero)
{
    if (Pstream::master())
    {
        file_ = seriesFile::New(mesh_.time(), "granularDiagnostics", "courant.dat");
        file_().precision(12);
        file_()
            << "# Courant numbers 0.5 dt sum|phi|/V of the step (dt the step"
            << " taken) by kind of cell (" << alpha1.name() << " > "
            << interfaceHigh << ": grains; " << interfaceLow << " to "
            << interfaceHigh << ": interface; below: ambient), the largest"
            << " (0 at (0 0 0) without such cells) and its cell centre; the"
            << " next step the limits ask (requestedDeltaT), the one taken"
            << " (nextDeltaT: write times adjust it) and what set it: the"
            << " kind of cells, growth (the rise damped to at most 1.2),"
            << " maxDeltaT, or fixed (adjustTimeStep no)" << nl
            << "# courantCells " << cellSelectionNames[selection_] << nl
            << "# Time\tdeltaT";
        for (const word& kind : cellKindNames)
        {
            file_()
                << tab << kind << "Co" << tab << kind << "X"
                << tab << kind << "Y" << tab << kind << "Z";
        }
        file_() << tab << "requestedDeltaT\tnextDeltaT\tlimitedBy" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::granularCourant::update()
{
    const scalar deltaT = mesh_.time().deltaTValue();
    const scalarField& V = mesh_.V().field();
    const scalarField& a = alpha1_.primitiveField();

    CoNum_ = 0;
    meanCoNum_ = 0;
    alphaCoNum_ = 0;
    meanAlphaCoNum_ = 0;
    kindCo_ = Zero;
    kindWhere_ = Zero;

    // Every rank takes part in the reductions below: no guard on the local
    // faces (a rank without internal faces would leave the others waiting)
    {
        const scalarField sumPhi
        (
            fvc::surfaceSum(mag(phi_))().primitiveField()
        );

        // The same expressions as interFoam's CourantNo.H and
        // alphaCourantNo.H, so that courantCells all steps as interFoam does
        // to the bit
        const scalarField nearInterfaceSumPhi
        (
            pos0(a - interfaceLow)*pos0(interfaceHigh - a)*sumPhi
        );

        CoNum_ = 0.5*gMax(sumPhi/V)*deltaT;
        meanCoNum_ = 0.5*(gSum(sumPhi)/gSum(V))*deltaT;
        alphaCoNum_ = 0.5*gMax(nearInterfaceSumPhi/V)*deltaT;
        meanAlphaCoNum_ = 0.5*(gSum(nearInterfaceSumPhi)/gSum(V))*deltaT;

        FixedList<Tuple2<scalar, point>, 3> largest
        (
            Tuple2<scalar, point>(-1, point::zero)
        );
        const vectorField& C = mesh_.C().primitiveField();

        forAll(a, celli)
        {
            const label kind =
                a[celli] > interfaceHigh ? grains
              : a[celli] >= interfaceLow ? interface
              : ambient;

            const scalar Co = 0.5*sumPhi[celli]/V[celli]*deltaT;
            if (Co > largest[kind].first())
            {
                largest[kind] = Tuple2<scalar, point>(Co, C[celli]);
            }
        }

        forAll(largest, kind)
        {
            reduce(largest[kind], maxFirstOp<scalar>());
            kindCo_[kind] = max(largest[kind].first(), scalar(0));
            kindWhere_[kind] = largest[kind].second();
        }
    }

    Info<< "Courant Number mean: " << meanCoNum_
        << " max: " << CoNum_ << endl;

    Info<< "Interface Courant Number mean: " << meanAlphaCoNum_
        << " max: " << alphaCoNum_ << endl;

    Info<< "Courant by cells:";
    forAll(kindCo_, kind)
    {
        Info<< (kind ? ", " : " ") << cellKindNames[kind] << ' '
            << kindCo_[kind] << " at " << kindWhere_[kind];
    }
    Info<< endl;
}


void Foam::granularCourant::setDeltaT
(
    const bool adjust,
    const scalar maxCo,
    const scalar maxAlphaCo,
    const scalar maxDeltaT
)
{
    Time& runTime = const_cast<Time&>(mesh_.time());
    const scalar deltaT0 = runTime.deltaTValue();

    word limitedBy("fixed");
    scalar requested = deltaT0;

    if (adjust)
    {
        // The factor each limit allows, and which kind of cell gives it
        scalar maxDeltaTFact = GREAT;
        label limiting = -1;

        const auto allow = [&](const scalar limit, const scalar Co, label kind)
        {
            const scalar fact = limit/(Co + SMALL);
            if (fact < maxDeltaTFact)
            {
                maxDeltaTFact = fact;
                limiting = kind;
            }
        };

        if (selection_ == cellSelection::all)
        {
            // interFoam's min(maxCo/(CoNum + SMALL), maxAlphaCo/...)
            label kindOfMax = grains;
            forAll(kindCo_, kind)
            {
                if (kindCo_[kind] > kindCo_[kindOfMax])
                {
                    kindOfMax = kind;
                }
            }
            allow(maxCo, CoNum_, kindOfMax);
            allow(maxAlphaCo, alphaCoNum_, interface);
        }
        else
        {
            allow(maxCo, max(kindCo_[grains], kindCo_[interface]),
                kindCo_[grains] >= kindCo_[interface] ? grains : interface);
            allow(maxAlphaCo, alphaCoNum_, interface);
            allow(maxAmbientCo_, kindCo_[ambient], ambient);
        }

        const scalar deltaTFact =
            min(min(maxDeltaTFact, 1.0 + 0.1*maxDeltaTFact), 1.2);

        requested = min(deltaTFact*deltaT0, maxDeltaT);
        steps_.set(runTime, requested);

        // What set the step: maxDeltaT, the damped rise (at most 1.2 times
        // the last step, from rest too), or the cells of the smallest factor
        if (deltaTFact*deltaT0 > maxDeltaT)
        {
            limitedBy = "maxDeltaT";
        }
        else if (limiting < 0 || deltaTFact < maxDeltaTFact)
        {
            limitedBy = "growth";
        }
        else
        {
            limitedBy = cellKindNames[limiting];
        }

        // interFoam's line as it is (PyFoam reads the number), then the cause
        Info<< "deltaT = " << runTime.deltaTValue() << nl
            << "deltaT set by " << limitedBy << endl;
    }

    if (file_)
    {
        file_() << runTime.value() << tab << deltaT0;
        forAll(kindCo_, kind)
        {
            file_()
                << tab << kindCo_[kind]
                << tab << kindWhere_[kind].x()
                << tab << kindWhere_[kind].y()
                << tab << kindWhere_[kind].z();
        }
        file_()
            << tab << requested << tab << runTime.deltaTValue()
            << tab << limitedBy << endl;
    }
}


// ************************************************************************* //
