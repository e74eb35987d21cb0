/*---------------------------------------------------------------------------*\
    rheodrum: function objects for the continuum drum (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "granularRunaway.H"
#include "addToRunTimeSelectionTable.H"
#include "OSspecific.H"

#include <algorithm>
#include <cmath>

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(granularRunaway, 0);
    addToRunTimeSelectionTable(functionObject, granularRunaway, dictionary);
}
}


Foam::functionObjects::granularRunaway::granularRunaway
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    alphaName_("alpha.granular"),
    wallSpeed_(0),
    alphaBed_(0.5),
    speedLimit_(10),
    deltaTCollapse_(0.01),
    minSteps_(50),
    lastWrite_(runTime.timeName())
{
    read(dict);
}


bool Foam::functionObjects::granularRunaway::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    alphaName_ = dict.lookupOrDefault<word>("alpha", "alpha.granular");
    wallSpeed_ = mag(dict.get<scalar>("omega"))*dict.get<scalar>("radius");
    alphaBed_ = dict.lookupOrDefault<scalar>("alphaBed", 0.5);
    speedLimit_ = dict.lookupOrDefault<scalar>("speedLimit", 10);
    deltaTCollapse_ = dict.lookupOrDefault<scalar>("deltaTCollapse", 0.01);
    minSteps_ = dict.lookupOrDefault<label>("minSteps", 50);
    if (wallSpeed_ <= 0 || alphaBed_ <= 0 || alphaBed_ > 1 || speedLimit_ <= 0 || deltaTCollapse_ < 0 || minSteps_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "omega and radius must be non-zero and > 0, alphaBed in (0, 1], speedLimit > 0, deltaTCollapse >= 0, "
            << "minSteps >= 1" << exit(FatalIOError);
    }
    return true;
}


template<class Type>
Foam::label Foam::functionObjects::granularRunaway::nonFinite(const GeometricField<Type, fvPatchField, volMesh>& f)
{
    forAll(f, celli)
    {
        for (direction d = 0; d < pTraits<Type>::nComponents; ++d)
        {
            if (!std::isfinite(component(f[celli], d))) return celli;
        }
    }
    return -1;
}


void Foam::functionObjects::granularRunaway::diverged
(
    const string& check,
    const word& field,
    label cell,
    const string& value
)
{
    // A write at this very step holds the runaway's fields: set it aside, so nothing reads it as a result.
    const fileName now = time_.path()/time_.timeName();
    string setAside;
    if (time_.timeName() != lastWrite_ && isDir(now))
    {
        mv(now, now + ".diverged");
        setAside = "; the write at this step is set aside as " + time_.timeName() + ".diverged";
    }
    string where = "on another rank";
    if (cell >= 0)
    {
        const point& x = mesh_.C()[cell];
        where = "cell " + Foam::name(cell) + (Pstream::parRun() ? " of rank " + Foam::name(Pstream::myProcNo()) : "")
          + " at (" + Foam::name(x.x()) + " " + Foam::name(x.y()) + " " + Foam::name(x.z()) + ") m: " + value;
    }
    FatalErrorInFunction
        << type() << ": the run diverged at t = " << time_.timeName() << " s (step " << time_.timeIndex()
        << "): " << check.c_str() << ": field " << field << ", " << where.c_str()
        << ". Last good write: t = " << lastWrite_ << " s (earlier writes kept" << setAside.c_str() << ")."
        << exit(FatalError);
}


bool Foam::functionObjects::granularRunaway::execute()
{
    const volScalarField& alpha = lookupObject<volScalarField>(alphaName_);
    const volVectorField& U = lookupObject<volVectorField>("U");
    // Every check is collective: all ranks stop together and set their own write aside.
    const label badU = nonFinite(U), badAlpha = nonFinite(alpha),
        badP = foundObject<volScalarField>("p_rgh") ? nonFinite(lookupObject<volScalarField>("p_rgh")) : -1;
    const std::pair<word, label> fields[] = {{"U", badU}, {alphaName_, badAlpha}, {"p_rgh", badP}};
    for (const auto& f : fields)
    {
        if (returnReduce(f.second >= 0, orOp<bool>())) diverged("a field is not finite", f.first, f.second, "not a number");
    }

    scalar fastest = -1;
    label fastestCell = -1;
    forAll(U, celli)
    {
        if (alpha[celli] >= alphaBed_ && mag(U[celli]) > fastest)
        {
            fastest = mag(U[celli]);
            fastestCell = celli;
        }
    }
    const scalar fastestAnywhere = returnReduce(fastest, maxOp<scalar>());
    if (fastest < fastestAnywhere) fastestCell = -1;
    fastest = fastestAnywhere;
    if (fastest > speedLimit_*wallSpeed_)
    {
        diverged
        (
            "a granular cell moves faster than speedLimit " + Foam::name(speedLimit_) + " x the wall speed "
          + Foam::name(wallSpeed_) + " m/s",
            "U", fastestCell, Foam::name(fastest) + " m/s (" + Foam::name(fastest/wallSpeed_) + " x the wall speed)"
        );
    }

    const scalar dt = time_.deltaTValue();
    if (label(deltaTs_.size()) >= minSteps_)
    {
        std::vector<scalar> sorted(deltaTs_);
        std::nth_element(sorted.begin(), sorted.begin() + sorted.size()/2, sorted.end());
        const scalar median = sorted[sorted.size()/2];
        if (dt < deltaTCollapse_*median)
        {
            diverged
            (
                "the time step collapsed below deltaTCollapse " + Foam::name(deltaTCollapse_)
              + " x the median of the earlier steps " + Foam::name(median) + " s",
                "U", fastestCell,
                "deltaT " + Foam::name(dt) + " s; the fastest granular cell (this one) "
              + Foam::name(fastest/wallSpeed_) + " x the wall speed"
            );
        }
    }
    deltaTs_.push_back(dt);
    if (time_.writeTime()) lastWrite_ = time_.timeName();
    return true;
}


bool Foam::functionObjects::granularRunaway::write()
{
    return true;
}
