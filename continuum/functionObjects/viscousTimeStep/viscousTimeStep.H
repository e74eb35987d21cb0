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

Usage
    \table
        Property         | Description                              | Required | Default
        nu               | kinematic viscosity field (the mixture's) | no  | nu
        maxViscousNumber | limit of the viscous number; 0: none     | no       | 0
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
