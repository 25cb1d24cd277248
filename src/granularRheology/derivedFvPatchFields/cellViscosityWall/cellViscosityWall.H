/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

Class
    Foam::cellViscosityWall

Description
    The interface of a velocity wall condition whose wall flux takes the
    viscosity of the wall cells rather than the face viscosity: a wall model
    that sets the wall stress itself from the wall cell's state (a Coulomb
    wall: mu_w p at the slip it allows) would otherwise meet a face
    viscosity mu(I) p/gammaDot evaluated on the wall face, which makes the
    wall stress mu(I) p whatever the slip.

    A condition derives from it as well as from its fvPatchField; the
    rheology (granularRheology::correctWallViscosity, which the solver calls
    before the momentum equation) then sets the face viscosity of its patch
    to the wall cells' and keeps it for the condition to read
    (granularRheology::wallViscosity).

See also
    Foam::coulombWallFrictionFvPatchVectorField
    Foam::granularRheology

\*---------------------------------------------------------------------------*/

#ifndef cellViscosityWall_H
#define cellViscosityWall_H

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class cellViscosityWall Declaration
\*---------------------------------------------------------------------------*/

class cellViscosityWall
{
public:

    //- Destructor
    virtual ~cellViscosityWall() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
