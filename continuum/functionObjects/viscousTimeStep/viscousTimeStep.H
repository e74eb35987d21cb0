/*---------------------------------------------------------------------------*\
    rheodrum: function objects for the continuum drum (OpenFOAM v1912)

Class
    Foam::functionObjects::viscousTimeStep

Description
    Limits the time step by a viscous number: dt <= maxViscousNumber / max_f(|dnu_f| delta_f^2),
    dnu_f the jump of the viscosity across face f and delta_f its inverse cell-centre distance.
    interFoam treats the transpose part of the viscous stress, div(nu dev2(T(grad U))),
    explicitly, and the mu(I) viscosity is lagged. For an incompressible flow that part is
    grad(nu).(grad U)^T: only where nu varies, between the capped bed and the flowing layer, and
    there it makes the drum oscillate once dnu dt/dx^2 exceeds a few (measured in
    docs/continuum.md), whatever the law. Reports the limit at each write.

    \verbatim
    viscousTimeStep
    {
        type              viscousTimeStep;
        libs              ("libdrumFunctionObjects.so");
        nu                nu1;    // the granular phase's kinematic viscosity field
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
    scalar maxViscousNumber_;
    label limitedSteps_;
    scalar smallestDeltaT_;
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
