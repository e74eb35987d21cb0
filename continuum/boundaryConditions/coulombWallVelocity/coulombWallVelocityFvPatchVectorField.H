/*---------------------------------------------------------------------------*\
    rheodrum: boundary conditions for OpenFOAM v1912

Class
    Foam::coulombWallVelocityFvPatchVectorField

Group
    grpWallBoundaryConditions

Description
    A rotating wall with Coulomb friction for the granular phase (SPEC 5c): the bed sticks to
    the wall while the wall shear stress it needs is below muW p, and slides with the shear
    stress at muW p, opposing the slip, beyond. With u_t the tangential velocity of the cell
    next to a face relative to the wall (rotatingWallVelocity's motion), eta the mixture's
    dynamic viscosity at the face and 1/delta its deltaCoeff, the stress that sticking needs
    is tauStick = eta |u_t|/delta. A face sticks (the wall's velocity, fixed) while
    tauStick <= muW p; otherwise it fixes only the normal velocity (no penetration) and the
    tangential gradient -(muW p/eta) u_t/|u_t|, so that the momentum equation takes exactly
    muW p through it (a directionMixed condition). That is Coulomb's law unregularised, with
    the stick/slide switch and eta, p of the latest evaluation. A sliding face keeps sliding
    while its slip has the sign of u_t (tauStick = eta |u_s|/delta + muW p there), and sticks
    when the slip stops. p is the pressure the mu(I) model of the granular phase uses (its
    pressure entry: total, or granular), floored at 0. Faces whose granular volume fraction
    is below alphaMin (the air) stick: the air's wall is no-slip.

Usage
    \table
        Property     | Description                                   | Required | Default
        origin       | origin of rotation                            | yes      |
        axis         | axis of rotation                              | yes      |
        omega        | angular speed of the wall [rad/s] (Function1) | yes      |
        muW          | wall friction coefficient, >= 0               | yes      |
        phase        | the granular phase (of transportProperties)   | no       | granular
        alphaMin     | granular fraction below which a face sticks, in (0, 1] | no | 0.5
        value        | the face velocities (a restart's)             | no       | the wall's
    \endtable

    Example:
    \verbatim
    drumWall
    {
        type            coulombWallVelocity;
        origin          (0 0 0);
        axis            (0 0 1);
        omega           2.3143;
        muW             0.35;
    }
    \endverbatim

    Needs the case's transportProperties to be a two-phase mixture whose first phase (the
    granular one) has a mu(I) viscosity model (libmuIViscosityModels).

See also
    Foam::rotatingWallVelocityFvPatchVectorField
    Foam::directionMixedFvPatchField
    Foam::viscosityModels::muIViscosity

SourceFiles
    coulombWallVelocityFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef coulombWallVelocityFvPatchVectorField_H
#define coulombWallVelocityFvPatchVectorField_H

#include "directionMixedFvPatchFields.H"
#include "Function1.H"

namespace Foam
{

class coulombWallVelocityFvPatchVectorField
:
    public directionMixedFvPatchVectorField
{
    // Private data

        vector origin_;
        vector axis_;
        autoPtr<Function1<scalar>> omega_;
        scalar muW_;
        word phase_;
        scalar alphaMin_;

        //- The coefficients read and checked (errors name the entry and the allowed range)
        void readCoeffs(const dictionary& dict);

        //- The wall's velocity at the faces (rotatingWallVelocity's), tangential
        tmp<vectorField> wallVelocity() const;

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

        //- Stick (the wall's velocity) or slide (the Coulomb stress) at each face
        virtual void updateCoeffs();

        virtual void write(Ostream&) const;
};

}

#endif
