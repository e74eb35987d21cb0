#include "coulombWallVelocityFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"

void Foam::coulombWallVelocityFvPatchVectorField::readCoeffs(const dictionary& dict)
{
    muW_ = dict.get<scalar>("muW");
    alphaMin_ = dict.lookupOrDefault<scalar>("alphaMin", 0.5);
    if (muW_ < 0)
    {
        FatalIOErrorInFunction(dict) << "muW " << muW_ << ": must be >= 0" << exit(FatalIOError);
    }
    if (alphaMin_ <= 0 || alphaMin_ > 1)
    {
        FatalIOErrorInFunction(dict) << "alphaMin " << alphaMin_ << ": must be in (0, 1]" << exit(FatalIOError);
    }
}


Foam::coulombWallVelocityFvPatchVectorField::coulombWallVelocityFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    rotatingWallVelocityFvPatchVectorField(p, iF),
    muW_(0),
    alphaMin_(0.5)
{}


Foam::coulombWallVelocityFvPatchVectorField::coulombWallVelocityFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    rotatingWallVelocityFvPatchVectorField(p, iF, dict)
{
    readCoeffs(dict);
}


Foam::coulombWallVelocityFvPatchVectorField::coulombWallVelocityFvPatchVectorField
(
    const coulombWallVelocityFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    rotatingWallVelocityFvPatchVectorField(ptf, p, iF, mapper),
    muW_(ptf.muW_),
    alphaMin_(ptf.alphaMin_)
{}


Foam::coulombWallVelocityFvPatchVectorField::coulombWallVelocityFvPatchVectorField
(
    const coulombWallVelocityFvPatchVectorField& ptf
)
:
    rotatingWallVelocityFvPatchVectorField(ptf),
    muW_(ptf.muW_),
    alphaMin_(ptf.alphaMin_)
{}


Foam::coulombWallVelocityFvPatchVectorField::coulombWallVelocityFvPatchVectorField
(
    const coulombWallVelocityFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    rotatingWallVelocityFvPatchVectorField(ptf, iF),
    muW_(ptf.muW_),
    alphaMin_(ptf.alphaMin_)
{}


void Foam::coulombWallVelocityFvPatchVectorField::limitViscosity
(
    scalarField& nu,
    const scalarField& p,
    const scalarField& alpha,
    const scalar rho
) const
{
    const vectorField n(patch().nf());
    const vectorField relative(patchInternalField() - *this);
    const scalarField slip(mag(relative - n*(n & relative)));
    const scalarField& deltaCoeffs = patch().deltaCoeffs();
    forAll(nu, facei)
    {
        const scalar tauMax = muW_*max(p[facei], scalar(0));
        if (alpha[facei] >= alphaMin_ && rho*nu[facei]*slip[facei]*deltaCoeffs[facei] > tauMax)
        {
            nu[facei] = tauMax/(rho*slip[facei]*deltaCoeffs[facei]);
        }
    }
}


void Foam::coulombWallVelocityFvPatchVectorField::write(Ostream& os) const
{
    rotatingWallVelocityFvPatchVectorField::write(os);
    os.writeEntry("muW", muW_);
    os.writeEntry("alphaMin", alphaMin_);
}


namespace Foam
{
    makePatchTypeField(fvPatchVectorField, coulombWallVelocityFvPatchVectorField);
}
