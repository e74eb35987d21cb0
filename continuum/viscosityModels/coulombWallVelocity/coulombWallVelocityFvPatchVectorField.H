/*---------------------------------------------------------------------------*\
    rheodrum: mu(I) viscosity models for OpenFOAM v1912

Class
    Foam::coulombWallVelocityFvPatchVectorField

Group
    grpWallBoundaryConditions

Description
    A rotating wall with Coulomb friction for the granular phase (SPEC 5c): the bed sticks to
    the wall while the wall shear stress it needs is below muW p, and slides with the shear
    stress at muW p, against the slip, beyond.

    The velocity is the wall's (rotatingWallVelocity's motion, fixed in every component); the
    friction limits the granular viscosity at the wall's faces, as OpenFOAM's wall functions do
    for nut: with u_t the tangential velocity of the cell next to a face relative to the wall
    and 1/delta the face's deltaCoeff, the mu(I) model (muIViscosity) caps its face value at

        nu_w = muW p/(rho |u_t|/delta),

    so that the stress through the face, rho nu |u_t|/delta, is min(its own, muW p): Coulomb's
    law, with the switch and p, u_t of the latest evaluation, while the momentum equation takes
    the wall's drag implicitly. The slip is the jump between the wall and the bed next to it,
    across the wall's half cell. (A condition that fixes the normal velocity and the tangential
    stress, directionMixed, cannot slide on a curved wall in OpenFOAM's segregated momentum
    solve: on a face not aligned with the axes each component takes part of the normal's implicit
    coefficient, a lagged drag eta/delta on the slip's change, which holds a capped bed still;
    docs/continuum.md, "The Coulomb wall".) p is the pressure of the model (its pressure entry:
    total, or granular), floored at 0. Faces whose granular volume fraction is below alphaMin
    (the air) stick, as with no slip.

Usage
    \table
        Property     | Description                                   | Required | Default
        origin       | origin of rotation                            | yes      |
        axis         | axis of rotation                              | yes      |
        omega        | angular speed of the wall [rad/s] (Function1) | yes      |
        muW          | wall friction coefficient, >= 0               | yes      |
        alphaMin     | granular fraction below which a face sticks, in (0, 1] | no | 0.5
    \endtable

    Example:
    \verbatim
    drumWall
    {
        type            coulombWallVelocity;
        origin          (0 0 0);
        axis            (0 0 1);
        omega           2.3143;
        muW             0.2;
    }
    \endverbatim

    Acts through a mu(I) viscosity model (libmuIViscosityModels, which holds this class) of the
    phase whose velocity this is; with another viscosity model the wall has no slip. Equation
    relaxation of U does not touch it.

See also
    Foam::rotatingWallVelocityFvPatchVectorField
    Foam::viscosityModels::muIViscosity
    Foam::nutWallFunctionFvPatchScalarField

SourceFiles
    coulombWallVelocityFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef coulombWallVelocityFvPatchVectorField_H
#define coulombWallVelocityFvPatchVectorField_H

#include "rotatingWallVelocityFvPatchVectorField.H"

namespace Foam
{

class coulombWallVelocityFvPatchVectorField
:
    public rotatingWallVelocityFvPatchVectorField
{
    // Private data

        scalar muW_;
        scalar alphaMin_;

        //- The coefficients read and checked (errors name the entry and the allowed range)
        void readCoeffs(const dictionary& dict);

public:

    //- Runtime type information
    TypeName("coulombWallVelocity");


    // Constructors

        coulombWallVelocityFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        coulombWallVelocityFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        coulombWallVelocityFvPatchVectorField
        (
            const coulombWallVelocityFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        coulombWallVelocityFvPatchVectorField(const coulombWallVelocityFvPatchVectorField&);

        coulombWallVelocityFvPatchVectorField
        (
            const coulombWallVelocityFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>(new coulombWallVelocityFvPatchVectorField(*this));
        }

        virtual tmp<fvPatchVectorField> clone(const DimensionedField<vector, volMesh>& iF) const
        {
            return tmp<fvPatchVectorField>(new coulombWallVelocityFvPatchVectorField(*this, iF));
        }


    // Member functions

        //- Cap the granular phase's kinematic viscosity nu at the faces (density rho, pressure p,
        //  granular fraction alpha there) so that the wall's stress is at most muW p
        void limitViscosity
        (
            scalarField& nu,
            const scalarField& p,
            const scalarField& alpha,
            const scalar rho
        ) const;

        virtual void write(Ostream&) const;
};

}

#endif
