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
    illPosed_(false),
    alphaName_(),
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
    const word number = dict.lookupOrDefault<word>("number", "jump");
    if (number != "jump" && number != "illPosed")
    {
        FatalIOErrorInFunction(dict)
            << "number " << number << " is not jump or illPosed" << exit(FatalIOError);
    }
    illPosed_ = number == "illPosed";
    alphaName_ = dict.lookupOrDefault<word>("alpha", word::null);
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
    scalar rate = 0;  // max over faces of |jump of nu| delta^2, or of nu delta^2 where ill-posed [1/s]
    if (illPosed_)
    {
        if
        (
            !mesh_.foundObject<volScalarField>("muIWellposedness")
         || !mesh_.foundObject<volScalarField>("muIRegularised")
        )
        {
            return true;
        }
        const volScalarField& C = mesh_.lookupObject<volScalarField>("muIWellposedness");
        const volScalarField& reg = mesh_.lookupObject<volScalarField>("muIRegularised");
        // In the phase (alpha >= 0.5) where one is named: the law's C means nothing in the air.
        const volScalarField* alpha =
            alphaName_.empty() ? nullptr : mesh_.findObject<volScalarField>(alphaName_);
        const auto grows = [&](const label c)
        {
            return C[c] > 0 && reg[c] < 0.5 && (!alpha || (*alpha)[c] >= 0.5);
        };
        forAll(own, facei)
        {
            // The growing cell's own viscosity: a rigid neighbour's is no wave's.
            const scalar d2 = sqr(delta[facei]);
            if (grows(own[facei])) rate = max(rate, nu[own[facei]]*d2);
            if (grows(nei[facei])) rate = max(rate, nu[nei[facei]]*d2);
        }
    }
    else
    {
        forAll(own, facei)
        {
            rate = max(rate, mag(nu[own[facei]] - nu[nei[facei]])*sqr(delta[facei]));
        }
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
    Info<< type() << ": largest viscous number " << (illPosed_ ? "nu dt/dx^2 where ill-posed" : "dnu dt/dx^2")
        << " so far " << largestViscousNumber_;
    if (maxViscousNumber_ > 0)
    {
        Info<< ", " << limitedSteps_ << " steps limited to " << maxViscousNumber_;
    }
    Info<< ", smallest dt " << smallestDeltaT_ << " s" << endl;
    return true;
}


// ************************************************************************* //
