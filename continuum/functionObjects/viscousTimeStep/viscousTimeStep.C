/*---------------------------------------------------------------------------*\
    rheodrum: function objects for the continuum drum (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "viscousTimeStep.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(viscousTimeStep, 0);
    addToRunTimeSelectionTable(functionObject, viscousTimeStep, dictionary);
}
}


Foam::functionObjects::viscousTimeStep::viscousTimeStep
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    nuName_("nu"),
    maxViscousNumber_(0),
    limitedSteps_(0),
    smallestDeltaT_(GREAT),
    largestViscousNumber_(0),
    adjusting_(false)
{
    read(dict);
}


bool Foam::functionObjects::viscousTimeStep::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    nuName_ = dict.lookupOrDefault<word>("nu", "nu");
    maxViscousNumber_ = dict.lookupOrDefault<scalar>("maxViscousNumber", 0);
    if (maxViscousNumber_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "maxViscousNumber " << maxViscousNumber_ << " must be >= 0 (0: no limit)" << exit(FatalIOError);
    }
    return true;
}


bool Foam::functionObjects::viscousTimeStep::adjustTimeStep()
{
    // The viscosity is not registered before the transport model exists (first call).
    if (!mesh_.foundObject<volScalarField>(nuName_))
    {
        return true;
    }
    const volScalarField& nu = mesh_.lookupObject<volScalarField>(nuName_);
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const surfaceScalarField& delta = mesh_.deltaCoeffs();
    scalar rate = 0;  // max over faces of |jump of nu| delta^2 [1/s]
    forAll(own, facei)
    {
        rate = max(rate, mag(nu[own[facei]] - nu[nei[facei]])*sqr(delta[facei]));
    }
    reduce(rate, maxOp<scalar>());
    if (rate <= 0)
    {
        return true;
    }
    const scalar limit = maxViscousNumber_/rate;
    if (maxViscousNumber_ > 0 && time_.deltaTValue() > limit && !adjusting_)
    {
        // Adjusted, so that writes still land on their times; that adjustment calls the
        // function objects again, which must not recurse.
        adjusting_ = true;
        const_cast<Time&>(time_).setDeltaT(limit, true);
        adjusting_ = false;
        ++limitedSteps_;
    }
    smallestDeltaT_ = min(smallestDeltaT_, time_.deltaTValue());
    largestViscousNumber_ = max(largestViscousNumber_, rate*time_.deltaTValue());
    return true;
}


bool Foam::functionObjects::viscousTimeStep::execute()
{
    return true;
}


bool Foam::functionObjects::viscousTimeStep::write()
{
    Info<< type() << ": largest viscous number dnu dt/dx^2 so far " << largestViscousNumber_;
    if (maxViscousNumber_ > 0)
    {
        Info<< ", " << limitedSteps_ << " steps limited to " << maxViscousNumber_;
    }
    Info<< ", smallest dt " << smallestDeltaT_ << " s" << endl;
    return true;
}


// ************************************************************************* //
