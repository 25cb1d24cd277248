/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::regularisation

Description
    Abstract base class of the regularisations of the mu(I) viscosity at
    vanishing strain rate.

    The effective viscosity eta = mu(I) p/|gammaDot| is unbounded as
    |gammaDot| -> 0. A regularisation replaces |gammaDot| by a regularised
    rate gammaDotR(|gammaDot|) > 0, used both in the inertial number
    I = gammaDotR d/sqrt(p/rhoS) and in eta = mu(I) p/gammaDotR. Whatever the
    regularisation, granularRheology then caps eta at etaMax and floors the
    pressure at pMin.

    A regularisation declares its coefficients, keyword, meaning,
    dimensions and range, once in a static coefficients() (a
    granularInput::coefficientList) that its read() reads them with, so that
    the reader of the shared rheology dictionary refuses any other keyword
    and holds the keywords of a regularisation not selected to their own
    ranges. Adding a regularisation is one new class pair derived from this
    one, registered with addToRunTimeSelectionTable and
    granularInput::addCoefficients, plus one line in Make/files.

Usage
    \verbatim
    regularisation  ChauchatMedale;
    lambda          1e-6;       // [1/s]
    \endverbatim

SourceFiles
    regularisation.C

\*---------------------------------------------------------------------------*/

#ifndef regularisation_H
#define regularisation_H

#include "dictionary.H"
#include "scalarField.H"
#include "autoPtr.H"
#include "HashTable.H"
#include "coefficientList.H"
#include "runTimeSelectionTables.H"
#include "typeInfo.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class regularisation Declaration
\*---------------------------------------------------------------------------*/

class regularisation
{
public:

    //- Runtime type information
    TypeName("regularisation");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            regularisation,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        regularisation() = default;

        //- No copy construct
        regularisation(const regularisation&) = delete;

        //- No copy assignment
        void operator=(const regularisation&) = delete;


    // Selectors

        //- Select the regularisation named by the keyword 'regularisation'
        static autoPtr<regularisation> New(const dictionary& dict);

        //- The coefficients of every regularisation, by name (each
        //  registers its coefficients() with granularInput::addCoefficients)
        static HashTable<granularInput::coefficientList>&
            coefficientsTable();


    //- Destructor
    virtual ~regularisation() = default;


    // Member Functions

        //- The regularised strain rate from |gammaDot| >= 0
        virtual scalar strainRate(const scalar gammaDot) const = 0;

        //- The regularised strain rate of a whole field
        virtual void strainRate
        (
            const scalarField& gammaDot,
            scalarField& result
        ) const;

        //- Read and check the coefficients
        virtual void read(const dictionary& dict) = 0;

        //- Write the coefficients
        virtual void write(Ostream& os) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
