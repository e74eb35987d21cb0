/*---------------------------------------------------------------------------*\
    rheodrum: function objects for the continuum drum (OpenFOAM v1912)

Class
    Foam::functionObjects::viscousTimeStep

Description
    The viscous number of the time step, dt max_f(|dnu_f| delta_f^2), dnu_f the jump of the
    viscosity across face f and delta_f its inverse cell-centre distance: reported at each write
    (its largest value so far), and with maxViscousNumber > 0 kept below that by limiting dt.
    interFoam's drum oscillates once this number exceeds a few (docs/continuum.md), so interFoam
    needs the limit (2); granularInterFoam runs at numbers of 1e4 and more without it.

    With number illPosed the number is dt max(nu_c delta_f^2) over the cells c where the mu(I) law
    is ill-posed and unregularised (muIWellposedness > 0, muIRegularised 0) and their faces f: the
    viscous number of the waves that can grow. Growth there is resolved only at numbers of a few
    hundredths (the Rhie-Chow term and the lagged viscosity act at tau = nu k^2 dt, not at the
    growth rate's lambda dt; continuum/verification/shear-growth, docs/stability.md).

Usage
    \table
        Property         | Description                              | Required | Default
        nu               | kinematic viscosity field (the mixture's) | no  | nu
        maxViscousNumber | limit of the viscous number; 0: none     | no       | 0
        number           | jump (of nu across faces) or illPosed (nu in ill-posed, unregularised cells) | no | jump
        alpha            | for illPosed: the phase fraction field; only cells with alpha >= 0.5 | no | (all cells)
    \endtable

    Example:
    \verbatim
    viscousTimeStep
    {
        type              viscousTimeStep;
        libs              ("libdrumFunctionObjects.so");
        maxViscousNumber  2;
    }
    \endverbatim

SourceFiles
    viscousTimeStep.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_viscousTimeStep_H
#define functionObjects_viscousTimeStep_H

#include "fvMeshFunctionObject.H"

namespace Foam
{
namespace functionObjects
{

class viscousTimeStep
:
    public fvMeshFunctionObject
{
    word nuName_;
    bool illPosed_;
    word alphaName_;
    scalar maxViscousNumber_;
    label limitedSteps_;
    scalar smallestDeltaT_;
    scalar largestViscousNumber_;
    bool adjusting_;

public:

    TypeName("viscousTimeStep");

    viscousTimeStep(const word& name, const Time& runTime, const dictionary& dict);
    virtual ~viscousTimeStep() = default;

    virtual bool read(const dictionary& dict);
    virtual bool execute();
    virtual bool write();
    virtual bool adjustTimeStep();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
