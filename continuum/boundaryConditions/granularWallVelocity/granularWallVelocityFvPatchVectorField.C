/*---------------------------------------------------------------------------*\
    rheodrum: boundary conditions for the continuum drum (OpenFOAM v1912)
\*---------------------------------------------------------------------------*/

#include "granularWallVelocityFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularWallVelocityFvPatchVectorField::granularWallVelocityFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    directionMixedFvPatchVectorField(p, iF),
    origin_(Zero),
    axis_(Zero),
    omega_(),
    alphaName_("alpha.granular")
{
    refValue() = Zero;
    refGrad() = Zero;
    valueFraction() = Zero;
}


Foam::granularWallVelocityFvPatchVectorField::granularWallVelocityFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    directionMixedFvPatchVectorField(p, iF),
    origin_(dict.get<vector>("origin")),
    axis_(dict.get<vector>("axis")),
    omega_(Function1<scalar>::New("omega", dict)),
    alphaName_(dict.lookupOrDefault<word>("alpha", "alpha.granular"))
{
    if (mag(axis_) < SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "axis " << axis_ << " of patch " << p.name() << " must not be zero" << exit(FatalIOError);
    }
    refGrad() = Zero;
    if (dict.found("value"))
    {
        refValue() = Zero;
        valueFraction() = sqr(patch().nf());
        fvPatchVectorField::operator=(vectorField("value", dict, p.size()));
    }
    else
    {
        updateCoeffs();
        evaluate();
    }
}


Foam::granularWallVelocityFvPatchVectorField::granularWallVelocityFvPatchVectorField
(
    const granularWallVelocityFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    directionMixedFvPatchVectorField(ptf, p, iF, mapper),
    origin_(ptf.origin_),
    axis_(ptf.axis_),
    omega_(ptf.omega_.clone()),
    alphaName_(ptf.alphaName_)
{}


Foam::granularWallVelocityFvPatchVectorField::granularWallVelocityFvPatchVectorField
(
    const granularWallVelocityFvPatchVectorField& ptf
)
:
    directionMixedFvPatchVectorField(ptf),
    origin_(ptf.origin_),
    axis_(ptf.axis_),
    omega_(ptf.omega_.clone()),
    alphaName_(ptf.alphaName_)
{}


Foam::granularWallVelocityFvPatchVectorField::granularWallVelocityFvPatchVectorField
(
    const granularWallVelocityFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    directionMixedFvPatchVectorField(ptf, iF),
    origin_(ptf.origin_),
    axis_(ptf.axis_),
    omega_(ptf.omega_.clone()),
    alphaName_(ptf.alphaName_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::granularWallVelocityFvPatchVectorField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const scalar om = omega_->value(this->db().time().timeOutputValue());
    const vectorField n(patch().nf());
    const vectorField Uwall(-om*((patch().Cf() - origin_) ^ (axis_/mag(axis_))));
    refValue() = Uwall - n*(n & Uwall);

    // Before the phase fraction exists (the first construction), the wall holds everything.
    scalarField alpha(patch().size(), 1);
    if (db().foundObject<volScalarField>(alphaName_))
    {
        alpha = min(max(patch().lookupPatchField<volScalarField, scalar>(alphaName_), scalar(0)), scalar(1));
    }
    const symmTensorField nn(sqr(n));
    valueFraction() = nn + alpha*(symmTensor::I - nn);

    directionMixedFvPatchVectorField::updateCoeffs();
}


void Foam::granularWallVelocityFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);
    os.writeEntry("origin", origin_);
    os.writeEntry("axis", axis_);
    omega_->writeData(os);
    os.writeEntryIfDifferent<word>("alpha", "alpha.granular", alphaName_);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField(fvPatchVectorField, granularWallVelocityFvPatchVectorField);
}
