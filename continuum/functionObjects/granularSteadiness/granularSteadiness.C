/*---------------------------------------------------------------------------*\
    rheodrum: function objects for the continuum drum (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "granularSteadiness.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(granularSteadiness, 0);
    addToRunTimeSelectionTable(functionObject, granularSteadiness, dictionary);
}
}


Foam::functionObjects::granularSteadiness::granularSteadiness
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    alphaName_("alpha.granular"),
    rho_(0),
    window_(0),
    tolerance_(0.01),
    lengthScale_(1),
    stopWhenSteady_(false),
    steadySince_(-1)
{
    read(dict);
    writeHeader(file(), "Granular phase: kinetic energy, centre of mass, changes over the window");
    writeCommented(file(), "Time");
    writeTabbed(file(), "energy");
    writeTabbed(file(), "centre_x");
    writeTabbed(file(), "centre_y");
    writeTabbed(file(), "energy_change");
    writeTabbed(file(), "centre_change");
    file() << endl;
}


bool Foam::functionObjects::granularSteadiness::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    alphaName_ = dict.lookupOrDefault<word>("alpha", "alpha.granular");
    rho_ = dict.get<scalar>("rho");
    const scalar omega = dict.get<scalar>("omega");
    window_ = dict.lookupOrDefault<scalar>("window", constant::mathematical::pi/omega);
    tolerance_ = dict.lookupOrDefault<scalar>("tolerance", 0.01);
    lengthScale_ = dict.get<scalar>("lengthScale");
    stopWhenSteady_ = dict.lookupOrDefault<bool>("stopWhenSteady", false);
    if (rho_ <= 0 || window_ <= 0 || tolerance_ <= 0 || lengthScale_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "rho, omega (or window), tolerance and lengthScale must be > 0" << exit(FatalIOError);
    }
    return true;
}


void Foam::functionObjects::granularSteadiness::change(scalar& energy, scalar& centre) const
{
    energy = centre = -1;
    if (history_.empty() || history_.back().t - history_.front().t < window_) return;
    scalar eMin = GREAT, eMax = -GREAT, eSum = 0, cMax = 0;
    for (const sample& s : history_)
    {
        eMin = min(eMin, s.energy);
        eMax = max(eMax, s.energy);
        eSum += s.energy;
        cMax = max(cMax, mag(s.centre - history_.back().centre));
    }
    energy = (eMax - eMin)/max(eSum/history_.size(), VSMALL);
    centre = cMax/lengthScale_;
}


bool Foam::functionObjects::granularSteadiness::execute()
{
    const volScalarField& alpha = lookupObject<volScalarField>(alphaName_);
    const volVectorField& U = lookupObject<volVectorField>("U");
    const scalarField& V = mesh_.V();
    const scalarField mass(rho_*alpha.primitiveField()*V);
    const scalar M = gSum(mass);
    const scalar energy = 0.5*gSum(mass*magSqr(U.primitiveField()));
    const vector centre = gSum(mass*mesh_.C().primitiveField())/max(M, VSMALL);
    const scalar t = time_.value();
    history_.push_back(sample{t, energy, centre});
    while (history_.size() > 2 && t - history_[1].t >= window_) history_.pop_front();

    scalar dE, dC;
    change(dE, dC);
    writeCurrentTime(file());
    file() << tab << energy << tab << centre.x() << tab << centre.y() << tab << dE << tab << dC << endl;
    if (dE >= 0 && dE < tolerance_ && dC < tolerance_ && steadySince_ < 0)
    {
        steadySince_ = t;
        Info<< type() << ": steady at t = " << t << " s: kinetic energy and centre of mass changed by "
            << 100*dE << " % and " << 100*dC << " % of the length scale over the last " << window_ << " s"
            << endl;
        if (stopWhenSteady_)
        {
            Info<< type() << ": stopWhenSteady: writing and ending the run" << endl;
            const_cast<Time&>(time_).writeAndEnd();
        }
    }
    else if (steadySince_ >= 0 && (dE >= tolerance_ || dC >= tolerance_))
    {
        Info<< type() << ": no longer steady at t = " << t << " s" << endl;
        steadySince_ = -1;
    }
    return true;
}


bool Foam::functionObjects::granularSteadiness::write()
{
    scalar dE, dC;
    change(dE, dC);
    const sample& s = history_.back();
    Info<< type() << ": t = " << s.t << " s, kinetic energy " << s.energy << " J/m, centre of mass "
        << s.centre.x() << " " << s.centre.y() << " m, change over " << window_ << " s: ";
    if (dE < 0) Info<< "(window not yet full)";
    else Info<< 100*dE << " % (energy), " << 100*dC << " % (centre)";
    Info<< (steadySince_ >= 0 ? ", steady" : "") << endl;
    return true;
}
