/*---------------------------------------------------------------------------*\
  granularInterFoam: mu(I) rheology for dense granular flows on OpenFOAM
-------------------------------------------------------------------------------
License
    This file is part of granularInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM itself.

\*---------------------------------------------------------------------------*/

#include "fluxReconstruction.H"
#include "fvcSurfaceIntegrate.H"
#include "extrapolatedCalculatedFvPatchFields.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::IOobject Foam::fluxReconstruction::cacheIO
(
    const fvMesh& mesh,
    const word& name
)
{
    // Not registered: a writeObjects function object must not find them
    return IOobject
    (
        "fluxReconstruction:" + name,
        mesh.time().timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE,
        false
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fluxReconstruction::fluxReconstruction(const fvMesh& mesh)
:
    mesh_(mesh),
    nf_(cacheIO(mesh, "nf"), mesh.Sf()/mesh.magSf()),
    invSum_(cacheIO(mesh, "invSum"), inv(fvc::surfaceSum(nf_*mesh.Sf())))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volVectorField>
Foam::fluxReconstruction::reconstruct(const surfaceScalarField& phi) const
{
    if (mesh_.changing())
    {
        FatalErrorInFunction
            << "The mesh moves or changes: the kept normals and inverse "
            << "tensors of fvc::reconstruct would be stale. This solver needs "
            << "a static mesh." << exit(FatalError);
    }

    auto tU = tmp<volVectorField>::New
    (
        IOobject
        (
            "volIntegrate(" + phi.name() + ')',
            phi.instance(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        invSum_ & fvc::surfaceSum(nf_*phi),
        extrapolatedCalculatedFvPatchField<vector>::typeName
    );

    tU.ref().correctBoundaryConditions();

    return tU;
}


Foam::tmp<Foam::volVectorField>
Foam::fluxReconstruction::reconstruct
(
    const tmp<surfaceScalarField>& tphi
) const
{
    tmp<volVectorField> tU(reconstruct(tphi()));
    tphi.clear();
    return tU;
}


// ************************************************************************* //
