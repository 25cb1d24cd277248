/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::viscosityModels::muI

Description
    The granular rheologies (granularRheology: localMuI, nonlocalFluidity,
    selected by the keyword 'rheology') as an incompressible viscosityModel,
    so that stock two-phase solvers (interFoam) and granularInterFoam use the
    same rheology with the same input.

    The kinematic viscosity is eta/(phi rhoS); the phase's 'rho' must equal
    phi rhoS (checked to 1e-6). Beside muICoeffs the phase dictionary may
    hold only transportModel and rho. The density of the ambient fluid, subtracted
    with its hydrostatic pressure from p (see granularRheology), is taken
    from the other phase of transportProperties unless rhoAmbient is given.

Usage
    constant/transportProperties of stock interFoam, with
    libs ("libgranularRheology.so"); in system/controlDict:
    \verbatim
    phases          (grains air);

    grains
    {
        transportModel  muI;
        muICoeffs
        {
            rheology        localMuI;       // or nonlocalFluidity
            frictionLaw     JopPouliquen;
            mus             0.382;
            mu2             0.643;
            I0              0.279;
            regularisation  cap;
            d               5e-4;
            rhoS            2450;
            phi             0.6;
            pMin            1e-3;
            etaMax          50;
        }
        rho             1470;
    }

    air
    {
        transportModel  Newtonian;
        nu              1.48e-05;
        rho             1;
    }

    sigma           0;
    \endverbatim

SourceFiles
    muI.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_muI_H
#define viscosityModels_muI_H

#include "viscosityModel.H"
#include "granularRheology.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

/*---------------------------------------------------------------------------*\
                             Class muI Declaration
\*---------------------------------------------------------------------------*/

class muI
:
    public viscosityModel
{
    // Private Data

        autoPtr<granularRheology> rheology_;


    // Private Member Functions

        //- The coefficient dictionary: muICoeffs, or the phase dictionary
        static const dictionary& coeffs(const dictionary& viscosityProperties);

        //- Check the phase dictionary's keywords where the coefficients
        //  have their sub-dictionary; otherwise the keywords of the phase
        //  dictionary the rheology must allow beside its own
        static wordList phaseKeywords(const dictionary& viscosityProperties);

        //- Density of the other phase of transportProperties, 0 if none
        static scalar otherPhaseDensity(const dictionary& viscosityProperties);

        //- Check the phase density against phi rhoS
        void checkDensity(const dictionary& viscosityProperties) const;


public:

    //- Runtime type information
    TypeName("muI");


    // Constructors

        muI
        (
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi
        );


    //- Destructor
    virtual ~muI() = default;


    // Member Functions

        const granularRheology& rheology() const
        {
            return *rheology_;
        }

        virtual tmp<volScalarField> nu() const override
        {
            return rheology_->nu();
        }

        virtual tmp<scalarField> nu(const label patchi) const override
        {
            return rheology_->nu(patchi);
        }

        virtual void correct() override
        {
            rheology_->correct();
        }

        virtual bool read(const dictionary& viscosityProperties) override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
