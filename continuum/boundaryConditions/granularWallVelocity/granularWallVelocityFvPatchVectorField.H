/*---------------------------------------------------------------------------*\
    rheodrum: boundary conditions for the continuum drum (OpenFOAM v1912)

Class
    Foam::granularWallVelocityFvPatchVectorField

Group
    grpWallBoundaryConditions

Description
    A rotating wall that holds the granular phase and lets the ambient phase slip: the
    normal velocity is zero, the tangential velocity is the wall's, Omega x (x - origin),
    weighted by the granular phase fraction alpha at the wall, and the cell's own (slip)
    weighted by 1 - alpha:

        U_b = n (n . 0) + alpha U_wall,t + (1 - alpha) U_cell,t

    For a granular bed under air this is rotatingWallVelocity for the bed, and it keeps the
    wall from dragging air into the bed where the free surface meets a descending wall: with
    a no-slip wall, the air in the wall cells there is carried down along the wall into a
    film that lubricates the bed.

Usage
    \table
        Property     | Description                           | Required | Default
        origin       | a point on the axis of rotation       | yes      |
        axis         | axis of rotation                      | yes      |
        omega        | angular speed [rad/s] (Function1 of time) | yes  |
        alpha        | name of the granular phase fraction   | no       | alpha.granular
    \endtable

    Example:
    \verbatim
    drumWall
    {
        type            granularWallVelocity;
        origin          (0 0 0);
        axis            (0 0 1);
        omega           2.31;
        value           uniform (0 0 0);
    }
    \endverbatim

SourceFiles
    granularWallVelocityFvPatchVectorField.C
\*---------------------------------------------------------------------------*/

#ifndef granularWallVelocityFvPatchVectorField_H
#define granularWallVelocityFvPatchVectorField_H

#include "directionMixedFvPatchFields.H"
#include "Function1.H"

namespace Foam
{

class granularWallVelocityFvPatchVectorField
:
    public directionMixedFvPatchVectorField
{
    // Private data

        vector origin_;
        vector axis_;
        autoPtr<Function1<scalar>> omega_;
        word alphaName_;

public:

    //- Runtime type information
    TypeName("granularWallVelocity");

    // Constructors

        granularWallVelocityFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        granularWallVelocityFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        granularWallVelocityFvPatchVectorField
        (
            const granularWallVelocityFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        granularWallVelocityFvPatchVectorField
        (
            const granularWallVelocityFvPatchVectorField&
        );

        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new granularWallVelocityFvPatchVectorField(*this)
            );
        }

        granularWallVelocityFvPatchVectorField
        (
            const granularWallVelocityFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new granularWallVelocityFvPatchVectorField(*this, iF)
            );
        }

    // Member Functions

        virtual void updateCoeffs();

        virtual void write(Ostream&) const;
};

} // End namespace Foam

#endif
