#include "coulombWallVelocityFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "incompressibleTwoPhaseMixture.H"
#include "muIViscosity.H"

void Foam::coulombWallVelocityFvPatchVectorField::readCoeffs(const dictionary& dict)
{
    muW_ = dict.get<scalar>("muW");
    phase_ = dict.lookupOrDefault<word>("phase", "granular");
    alphaMin_ = dict.lookupOrDefault<scalar>("alphaMin", 0.5);
    if (muW_ < 0)
    {
        FatalIOErrorInFunction(dict) << "muW " << muW_ << ": must be >= 0" << exit(FatalIOError);
    }
    if (alphaMin_ <= 0 || alphaMin_ > 1)
    {
        FatalIOErrorInFunction(dict) << "alphaMin " << alphaMin_ << ": must be in (0, 1]" << exit(FatalIOError);
    }
    if (mag(axis_) == 0)
    {
        FatalIOErrorInFunction(dict) << "axis " << axis_ << ": must not be zero" << exit(FatalIOError);
    }
}


Foam::tmp<Foam::vectorField> Foam::coulombWallVelocityFvPatchVectorField::wallVelocity() const
{
    const scalar om = omega_->value(this->db().time().timeOutputValue());
    const vectorField Up((-om)*((patch().Cf() - origin_) ^ (axis_/mag(axis_))));
    const vectorField n(patch().nf());
    return Up - n*(n & Up);
}


Foam::coulombWallVelocityFvPatchVectorField::coulombWallVelocityFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    directionMixedFvPatchVectorField(p, iF),
    origin_(Zero),
    axis_(0, 0, 1),
    omega_(nullptr),
    muW_(0),
    phase_("granular"),
    alphaMin_(0.5)
{}


Foam::coulombWallVelocityFvPatchVectorField::coulombWallVelocityFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    directionMixedFvPatchVectorField(p, iF),
    origin_(dict.get<vector>("origin")),
    axis_(dict.get<vector>("axis")),
    omega_(Function1<scalar>::New("omega", dict))
{
    readCoeffs(dict);
    refValue() = wallVelocity();
    refGrad() = Zero;
    valueFraction() = symmTensor::I;
    if (dict.found("value"))
    {
        fvPatchVectorField::operator=(vectorField("value", dict, p.size()));
    }
    else
    {
        fvPatchVectorField::operator=(refValue());
    }
}


Foam::coulombWallVelocityFvPatchVectorField::coulombWallVelocityFvPatchVectorField
(
    const coulombWallVelocityFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    directionMixedFvPatchVectorField(ptf, p, iF, mapper),
    origin_(ptf.origin_),
    axis_(ptf.axis_),
    omega_(ptf.omega_.clone()),
    muW_(ptf.muW_),
    phase_(ptf.phase_),
    alphaMin_(ptf.alphaMin_)
{}


Foam::coulombWallVelocityFvPatchVectorField::coulombWallVelocityFvPatchVectorField
(
    const coulombWallVelocityFvPatchVectorField& ptf
)
:
    directionMixedFvPatchVectorField(ptf),
    origin_(ptf.origin_),
    axis_(ptf.axis_),
    omega_(ptf.omega_.clone()),
    muW_(ptf.muW_),
    phase_(ptf.phase_),
    alphaMin_(ptf.alphaMin_)
{}


Foam::coulombWallVelocityFvPatchVectorField::coulombWallVelocityFvPatchVectorField
(
    const coulombWallVelocityFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    directionMixedFvPatchVectorField(ptf, iF),
    origin_(ptf.origin_),
    axis_(ptf.axis_),
    omega_(ptf.omega_.clone()),
    muW_(ptf.muW_),
    phase_(ptf.phase_),
    alphaMin_(ptf.alphaMin_)
{}


void Foam::coulombWallVelocityFvPatchVectorField::updateCoeffs()
{
    if (updated())
    {
        return;
    }
    const vectorField wall(wallVelocity());
    refValue() = wall;
    refGrad() = Zero;
    valueFraction() = symmTensor::I;

    const objectRegistry& db = this->db();
    if (db.foundObject<incompressibleTwoPhaseMixture>("transportProperties"))
    {
        const incompressibleTwoPhaseMixture& mixture =
            db.lookupObject<incompressibleTwoPhaseMixture>("transportProperties");
        const viscosityModels::muIViscosity* granular =
            dynamic_cast<const viscosityModels::muIViscosity*>(&mixture.nuModel1());
        if (!granular || mixture.phase1Name() != phase_)
        {
            FatalErrorInFunction
                << "patch " << patch().name() << ": coulombWallVelocity needs phase " << phase_
                << " to be the mixture's first phase, with a mu(I) viscosity model" << exit(FatalError);
        }
        const label patchi = patch().index();
        const vectorField n(patch().nf());
        const vectorField relative(patchInternalField() - wall);
        const vectorField ut(relative - n*(n & relative));
        // v1912's mixture.mu(patchi) returns a reference into a temporary: the whole field's.
        const tmp<volScalarField> tmu(mixture.mu());
        const scalarField& eta = tmu().boundaryField()[patchi];
        const scalarField p(max(granular->granularPressure()().boundaryField()[patchi], scalar(0)));
        const scalarField& alpha =
            patch().lookupPatchField<volScalarField, scalar>(mixture.alpha1().name());
        const scalarField& deltaCoeffs = patch().deltaCoeffs();
        forAll(ut, facei)
        {
            const scalar tauStick = eta[facei]*mag(ut[facei])*deltaCoeffs[facei];
            const scalar tauMax = muW_*p[facei];
            if (alpha[facei] >= alphaMin_ && eta[facei] > 0 && tauStick > tauMax)
            {
                valueFraction()[facei] = sqr(n[facei]);
                refGrad()[facei] = -(tauMax/eta[facei])*ut[facei]/mag(ut[facei]);
            }
        }
    }
    directionMixedFvPatchVectorField::updateCoeffs();
}


void Foam::coulombWallVelocityFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);
    os.writeEntry("origin", origin_);
    os.writeEntry("axis", axis_);
    omega_->writeData(os);
    os.writeEntry("muW", muW_);
    os.writeEntry("phase", phase_);
    os.writeEntry("alphaMin", alphaMin_);
    writeEntry("value", os);
}


namespace Foam
{
    makePatchTypeField(fvPatchVectorField, coulombWallVelocityFvPatchVectorField);
}
