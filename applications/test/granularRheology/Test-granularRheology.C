/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Application
    Test-granularRheology

Description
    Checks libgranularRheology against closed forms, on the mesh of a case.

    The rheology dictionary is constant/rheologyTest (sub-dictionary
    'rheology', as muICoeffs of transportProperties). On prescribed fields
    (simple shear U = (gammaDot z, 0, 0) at several inertial numbers, a
    uniform pressure, p = 0 and p near pMin) it compares gammaDot, I, mu,
    eta and yielded of every cell and boundary face with the closed forms
    computed here from the coefficients, to a relative 1e-10. It also checks
    the Barker-Gray constants I1N and A-, the continuity of mu at I1N, the
    well-posed range of the Jop et al. law, that read() takes new
    coefficients, and that a vanishing pressure floor (pMin 0) bounds I at
    IMax with finite mu and eta for both laws.

    With -nanInput, only the checks that a NaN pressure or velocity (a flow
    that blew up, with the floating-point traps off) gives NaN pGrain, I,
    mu and eta and NaN maxima of the statistics, not bounded values.

    Prints one line "PASS <check>" or "FAIL <check>: <why>" per check and
    exits with the number of failures.

Usage
    \verbatim
    Test-granularRheology                # all checks
    Test-granularRheology -checkInput    # only read the dictionary
    Test-granularRheology -nanInput      # only the NaN checks
    Test-granularRheology -nonlocal      # only the nonlocalFluidity checks
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "unitConversion.H"
#include "granularRheology.H"
#include "BarkerGray.H"
#include "JopPouliquen.H"
#include "emptyFvPatchFields.H"
#include "sigFpe.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

label nFailed = 0;

void report(const bool ok, const word& check, const string& why = "")
{
    if (ok)
    {
        Info<< "PASS " << check.c_str() << endl;
    }
    else
    {
        ++nFailed;
        Info<< "FAIL " << check.c_str() << ": " << why.c_str() << endl;
    }
}

scalar relErr(const scalar a, const scalar b)
{
    return mag(a - b)/max(mag(b), VSMALL);
}

//- Largest relative error of a field against a value on cells and patches
scalar maxRelErr(const volScalarField& f, const scalar exact)
{
    scalar e = 0;
    for (const scalar v : f.primitiveField())
    {
        e = max(e, relErr(v, exact));
    }
    for (const auto& pf : f.boundaryField())
    {
        if (pf.size() && !isA<emptyFvPatchScalarField>(pf))
        {
            for (const scalar v : pf)
            {
                e = max(e, relErr(v, exact));
            }
        }
    }
    return e;
}

//- Simple shear U = (gammaDot z, 0, 0), exact on cells and boundary faces
void setShear(volVectorField& U, const scalar gammaDot)
{
    const fvMesh& mesh = U.mesh();
    forAll(U, celli)
    {
        U[celli] = vector(gammaDot*mesh.C()[celli].z(), 0, 0);
    }
    auto& bf = U.boundaryFieldRef();
    forAll(bf, patchi)
    {
        const vectorField& Cf = mesh.C().boundaryField()[patchi];
        forAll(bf[patchi], facei)
        {
            bf[patchi][facei] = vector(gammaDot*Cf[facei].z(), 0, 0);
        }
    }
}

//- A NaN pressure or velocity (a flow that blew up, with the floating-point
//  traps off, as they are here) is not bounded away: pGrain, I, mu and eta
//  are NaN, for both laws, and so are the maxima of the statistics
void checkNaN
(
    const dictionary& dict,
    volVectorField& U,
    volScalarField& p
)
{
    sigFpe::unset();
    const scalar nan = std::numeric_limits<scalar>::quiet_NaN();
    const scalar p0 = 25;

    const auto allNaN = [](const volScalarField& f)
    {
        for (const scalar v : f.primitiveField())
        {
            if (!std::isnan(v))
            {
                return false;
            }
        }
        return true;
    };

    for (const word lawName : {"JopPouliquen", "BarkerGray"})
    {
        dictionary d2(dict);
        d2.set("frictionLaw", lawName);
        d2.set("muInf", 0.05);
        d2.set("alpha", 1.9);
        autoPtr<granularRheology> r2Ptr
        (
            granularRheology::New(d2, U, word::null, 0)
        );
        granularRheology& r2 = *r2Ptr;

        for (const word what : {"p", "U"})
        {
            p == dimensionedScalar("p", dimPressure, what == "p" ? nan : p0);
            setShear(U, 3.0);
            if (what == "U")
            {
                U == dimensionedVector("U", dimVelocity, vector(nan, 0, 0));
            }
            r2.correct();

            const word tag(lawName + " NaN " + what);
            if (what == "p")
            {
                report(allNaN(r2.pGrain()), tag + " pGrain", "not NaN");
            }
            report(allNaN(r2.I()), tag + " I", "I " + name(r2.I()[0]));
            report(allNaN(r2.muI()), tag + " mu", "mu " + name(r2.muI()[0]));
            report(allNaN(r2.eta()), tag + " eta", "eta " + name(r2.eta()[0]));
            report
            (
                std::isnan(r2.stats().maxI) && std::isnan(r2.stats().maxEta),
                tag + " statistics",
                "max I " + name(r2.stats().maxI)
            );
        }
    }
}

//- Homogeneous simple shear under a uniform pressure, with no gravity: the
//  fluidity of nonlocalFluidity relaxes to the local fluidity gammaDot/mu(I)
//  of its local law (linear mus + b I, or Jop-Pouliquen) and the friction it
//  carries, muI = eta gammaDot/p, is that law's mu(I), to 1e-6. The fluidity
//  starts at the uniform value of 0/fluidity, and the time step is t0.
void checkNonlocal
(
    const dictionary& dict,
    Time& runTime,
    volVectorField& U,
    volScalarField& p
)
{
    const scalar p0 = 25;
    const scalar d = dict.get<scalar>("d");
    const scalar rhoS = dict.get<scalar>("rhoS");
    const scalar mus = dict.get<scalar>("mus");
    const scalar mu2 = dict.get<scalar>("mu2");
    const scalar I0 = dict.get<scalar>("I0");
    const scalar b = (mu2 - mus)/I0;

    for (const word law : {"linear", "JopPouliquen"})
    {
        for (const scalar Itarget : {0.01, 0.1, 0.5})
        {
            dictionary d2(dict);
            d2.set("rheology", "nonlocalFluidity");
            d2.set("A", 0.48);
            d2.set("t0", runTime.deltaTValue());
            d2.set("localFluidity", law);
            p == dimensionedScalar("p", dimPressure, p0);
            const scalar gammaDot = Itarget*Foam::sqrt(p0/rhoS)/d;
            setShear(U, gammaDot);

            // 0/fluidity is read at the start time
            runTime.setTime(0, 0);
            autoPtr<granularRheology> r
            (
                granularRheology::New(d2, U, word::null, 0)
            );
            for (label step = 0; step < 200; ++step)
            {
                ++runTime;
                r->correct();
            }

            const scalar I = gammaDot*d/Foam::sqrt(p0/rhoS);
            const scalar muLocal =
                law == "linear"
              ? mus + b*I
              : mus + (mu2 - mus)*I/(I0 + I);
            const scalar gLocal = gammaDot/muLocal;
            const volScalarField& g =
                U.mesh().lookupObject<volScalarField>("fluidity");

            scalar errG = 0, errMu = 0, errEta = 0;
            forAll(g, celli)
            {
                errG = max(errG, mag(g[celli]/gLocal - 1));
                errMu = max(errMu, mag(r->muI()[celli]/muLocal - 1));
                errEta = max(errEta, mag(r->eta()[celli]*g[celli]/p0 - 1));
            }
            const word tag
            (
                "nonlocal " + law + " I " + Foam::name(Itarget)
            );
            report(errG < 1e-6, tag + " g = g_loc", "error " + name(errG));
            report(errMu < 1e-6, tag + " mu = mu_loc(I)", "error " + name(errMu));
            report(errEta < 1e-12, tag + " eta = p/g", "error " + name(errEta));
        }
    }
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addBoolOption("checkInput", "only read the rheology dictionary");
    argList::addBoolOption
    (
        "nanInput",
        "only the checks of NaN pressures and velocities (traps off)"
    );
    argList::addBoolOption
    (
        "nonlocal",
        "only the checks of rheology nonlocalFluidity in homogeneous shear"
        " (needs 0/fluidity)"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    IOdictionary testDict
    (
        IOobject
        (
            "rheologyTest",
            runTime.constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
    const dictionary& dict = testDict.subDict("rheology");

    volVectorField U
    (
        IOobject("U", runTime.timeName(), mesh),
        mesh,
        dimensionedVector("U", dimVelocity, Zero),
        calculatedFvPatchVectorField::typeName
    );
    volScalarField p
    (
        IOobject("p", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar("p", dimPressure, 0),
        calculatedFvPatchScalarField::typeName
    );
    volScalarField gh
    (
        IOobject("gh", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar("gh", dimVelocity*dimVelocity, 0),
        calculatedFvPatchScalarField::typeName
    );

    autoPtr<granularRheology> rheologyPtr
    (
        granularRheology::New(dict, U, word::null, 0)
    );
    granularRheology& rheology = *rheologyPtr;

    if (args.found("checkInput"))
    {
        Info<< "Input read" << endl;
        return 0;
    }

    if (args.found("nonlocal"))
    {
        checkNonlocal(dict, runTime, U, p);
        Info<< nl << (nFailed ? "FAILED " : "ALL PASSED ") << nFailed
            << " failure(s)" << endl;
        return nFailed;
    }

    if (args.found("nanInput"))
    {
        checkNaN(dict, U, p);
        Info<< nl << (nFailed ? "FAILED " : "ALL PASSED ") << nFailed
            << " failure(s)" << endl;
        return nFailed;
    }

    // Closed forms from the coefficients as written
    const scalar d = dict.get<scalar>("d");
    const scalar rhoS = dict.get<scalar>("rhoS");
    const scalar pMin = dict.get<scalar>("pMin");
    const scalar etaMax = dict.get<scalar>("etaMax");
    const scalar mus = dict.get<scalar>("mus");
    const scalar mu2 = dict.get<scalar>("mu2");
    const scalar I0 = dict.get<scalar>("I0");
    const scalar lambda = dict.getOrDefault<scalar>("lambda", 0);
    const word law(dict.get<word>("frictionLaw"));
    const word reg(dict.get<word>("regularisation"));

    if (law != frictionLaws::JopPouliquen::typeName)
    {
        FatalErrorInFunction
            << "The closed-form checks are written for the JopPouliquen law"
            << exit(FatalError);
    }

    const auto muExact = [&](scalar I) { return mus + (mu2 - mus)/(I0/I + 1); };
    const auto rateR = [&](scalar g)
    {
        return reg == "ChauchatMedale" ? Foam::sqrt(sqr(g) + sqr(lambda)) : g;
    };

    const scalar tol = 1e-10;

    // 1. Simple shear at several I, uniform pressure
    const scalar p0 = 25;
    p == dimensionedScalar("p", dimPressure, p0);

    for (const scalar Itarget : {1e-3, 0.02, 0.133, 0.5, 3.0})
    {
        const scalar gammaDot = Itarget*Foam::sqrt(p0/rhoS)/d;
        setShear(U, gammaDot);
        rheology.correct();

        const scalar gR = rateR(gammaDot);
        const scalar I = gR*d/Foam::sqrt(p0/rhoS);
        const scalar mu = muExact(I);
        const scalar eta = min(mu*p0/gR, etaMax);
        const scalar yielded = (eta*gammaDot >= mus*p0) ? 1 : 0;

        const word tag("shear I=" + name(Itarget));
        const scalar eG = maxRelErr(rheology.gammaDot(), gammaDot);
        const scalar eI = maxRelErr(rheology.I(), I);
        const scalar eMu = maxRelErr(rheology.muI(), mu);
        const scalar eEta = maxRelErr(rheology.eta(), eta);
        const scalar eY = maxRelErr(rheology.yielded(), yielded) + mag(yielded - rheology.yielded()[0]);
        const scalar eP = maxRelErr(rheology.pGrain(), p0);

        report(eG < tol, tag + " gammaDot", "rel. error " + name(eG));
        report(eP < tol, tag + " pGrain", "rel. error " + name(eP));
        report(eI < tol, tag + " I", "rel. error " + name(eI));
        report(eMu < tol, tag + " mu", "rel. error " + name(eMu));
        report(eEta < tol, tag + " eta", "rel. error " + name(eEta));
        report(eY < tol, tag + " yielded", "expected " + name(yielded));
    }

    // 2. Pressure at zero and near the floor
    for (const scalar pRaw : {0.0, -1.0, 0.5*pMin, 2*pMin})
    {
        p == dimensionedScalar("p", dimPressure, pRaw);
        const scalar gammaDot = 3.0;
        setShear(U, gammaDot);
        rheology.correct();

        const scalar pg = max(pRaw, pMin);
        const scalar gR = rateR(gammaDot);
        const scalar I = gR*d/Foam::sqrt(pg/rhoS);
        const scalar eta = min(muExact(I)*pg/gR, etaMax);

        const word tag("pressure p=" + name(pRaw));
        const scalar eP = maxRelErr(rheology.pGrain(), pg);
        const scalar eI = maxRelErr(rheology.I(), I);
        const scalar eEta = maxRelErr(rheology.eta(), eta);
        report(eP < tol, tag + " pGrain", "rel. error " + name(eP));
        report(eI < tol, tag + " I", "rel. error " + name(eI));
        report(eEta < tol && eta > 0, tag + " eta", "rel. error " + name(eEta));
    }

    // 3. At rest: eta is capped at etaMax (cap) or mu p/lambda (Chauchat-Medale)
    {
        p == dimensionedScalar("p", dimPressure, p0);
        setShear(U, 0);
        rheology.correct();
        const scalar eta =
            reg == "ChauchatMedale"
          ? min(muExact(lambda*d/Foam::sqrt(p0/rhoS))*p0/lambda, etaMax)
          : etaMax;
        const scalar e = maxRelErr(rheology.eta(), eta);
        report(e < tol, "rest eta", "rel. error " + name(e));
        report
        (
            maxRelErr(rheology.yielded(), 0) == 0 || rheology.yielded()[0] == 0,
            "rest not yielded", "a static cell is marked yielded"
        );
        report
        (
            rheology.stats().capFraction == (eta >= etaMax ? 1 : 0),
            "rest cap statistics",
            "cap fraction " + name(rheology.stats().capFraction)
        );
    }

    // 4. Gravity potential: pGrain = p - rhoAmbient gh
    {
        dictionary d2(dict);
        d2.set("rhoAmbient", 1.2);
        autoPtr<granularRheology> r2Ptr
        (
            granularRheology::New(d2, U, word::null, 0)
        );
        granularRheology& r2 = *r2Ptr;
        p == dimensionedScalar("p", dimPressure, p0);
        gh == dimensionedScalar("gh", gh.dimensions(), -10.0);
        r2.correct();
        const scalar e = maxRelErr(r2.pGrain(), p0 + 12.0);
        report(e < tol, "ambient hydrostatic pressure removed", "rel. error " + name(e));
        gh == dimensionedScalar("gh", gh.dimensions(), 0);
    }

    // 5. Well-posed range of the Jop et al. law (glass beads: mus tan 20.9,
    //    mu2 tan 32.76, I0 0.279): 0.01935 < I < 0.8523
    {
        dictionary lawDict;
        lawDict.add("mus", Foam::tan(degToRad(20.9)));
        lawDict.add("mu2", Foam::tan(degToRad(32.76)));
        lawDict.add("I0", 0.279);
        const frictionLaws::JopPouliquen jop(lawDict);
        const Pair<scalar> r = jop.wellPosedRange();
        report
        (
            relErr(r.first(), 0.019350) < 1e-4 && relErr(r.second(), 0.85227) < 1e-4,
            "Jop well-posed range",
            "got " + name(r.first()) + " to " + name(r.second())
        );
        report
        (
            mag(jop.wellPosedness(r.first())) < 1e-9
         && mag(jop.wellPosedness(r.second())) < 1e-9,
            "Jop criterion vanishes at the bounds", "C not zero"
        );
    }

    // 6. Barker-Gray constants (Barker & Gray JFM 2017 coefficients)
    {
        dictionary lawDict;
        lawDict.add("mus", 0.342);
        lawDict.add("mu2", 0.557);
        lawDict.add("I0", 0.069);
        lawDict.add("muInf", 0.05);
        lawDict.add("alpha", 1.9);
        const frictionLaws::BarkerGray bg(lawDict);
        const scalar I1N = bg.I1N();
        report
        (
            relErr(I1N, 3.962813017e-3) < 1e-8, "Barker-Gray I1N",
            "got " + name(I1N)
        );
        report
        (
            relErr(bg.Aminus(), 1.5640679066e4) < 1e-8, "Barker-Gray A-",
            "got " + name(bg.Aminus())
        );
        report
        (
            relErr(bg.mu(I1N), 0.3536880087) < 1e-8, "Barker-Gray mu(I1N)",
            "got " + name(bg.mu(I1N))
        );
        const scalar jump =
            mag(bg.mu(I1N*(1 - 1e-9)) - bg.mu(I1N*(1 + 1e-9)));
        report(jump < 1e-9, "Barker-Gray mu continuous at I1N", "jump " + name(jump));
        report
        (
            relErr(bg.I2N(), 16.9918747) < 1e-6, "Barker-Gray upper bound",
            "got " + name(bg.I2N())
        );
        bool lowWellPosed = true;
        for (scalar I = 1e-8; I < I1N; I *= 1.5)
        {
            lowWellPosed = lowWellPosed && bg.wellPosedness(I) < 0;
        }
        report(lowWellPosed, "Barker-Gray well posed below I1N", "C >= 0");
    }

    // 7. read() takes new coefficients and law
    {
        dictionary d2(dict);
        d2.set("mus", 0.3);
        d2.set("mu2", 0.5);
        autoPtr<granularRheology> r2Ptr
        (
            granularRheology::New(dict, U, word::null, 0)
        );
        granularRheology& r2 = *r2Ptr;
        r2.read(d2);
        report
        (
            relErr(r2.law().staticFriction(), 0.3) < tol
         && relErr(r2.law().mu(GREAT), 0.5) < 1e-6,
            "read() re-reads coefficients", "old coefficients kept"
        );
    }

    // 8. A vanishing pressure floor (pMin 0, as OpenFOAM reads 1e-300): I is
    //    bounded by IMax without overflow (floating-point exceptions are
    //    trapped), mu(I) and eta finite, eta 0 where the pressure is 0
    for (const word lawName : {"JopPouliquen", "BarkerGray"})
    {
        dictionary d2(dict);
        d2.set("pMin", 0.0);
        d2.set("frictionLaw", lawName);
        d2.set("muInf", 0.05);
        d2.set("alpha", 1.9);
        autoPtr<granularRheology> r2Ptr
        (
            granularRheology::New(d2, U, word::null, 0)
        );
        granularRheology& r2 = *r2Ptr;

        for (const scalar pRaw : {0.0, 1e-290})
        {
            p == dimensionedScalar("p", dimPressure, pRaw);
            setShear(U, 3.0);
            r2.correct();

            const scalar gR = rateR(3.0);
            const scalar I =
                pRaw > 0
              ? min(gR*d/Foam::sqrt(pRaw/rhoS), granularRheology::IMax)
              : granularRheology::IMax;
            const scalar mu = r2.law().mu(I);
            const scalar eta = min(mu*pRaw/gR, etaMax);

            const word tag(lawName + " pMin 0 p=" + name(pRaw));
            const scalar eI = maxRelErr(r2.I(), I);
            const scalar eMu = maxRelErr(r2.muI(), mu);
            const scalar eEta =
                eta > 0 ? maxRelErr(r2.eta(), eta) : gMax(mag(r2.eta())());
            report
            (
                eI < tol && std::isfinite(mu),
                tag + " I bounded", "I " + name(r2.I()[0])
            );
            report(eMu < tol, tag + " mu", "rel. error " + name(eMu));
            report(eEta < tol, tag + " eta", "error " + name(eEta));
        }
    }

    Info<< nl << (nFailed ? "FAILED " : "ALL PASSED ") << nFailed
        << " failure(s)" << endl;

    return nFailed;
}


// ************************************************************************* //
