/*---------------------------------------------------------------------------*\
    rheodrum: mu(I) viscosity models for OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "muIViscosity.H"
#include "coulombWallVelocityFvPatchVectorField.H"
#include "MuILaws.hpp"
#include "fvcGrad.H"
#include "fvcSnGrad.H"
#include "surfaceInterpolate.H"


namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(muIViscosity, 0);
}
}

const Foam::Enum<Foam::viscosityModels::muIViscosity::regularisationType>
Foam::viscosityModels::muIViscosity::regularisationTypeNames
({
    { regularisationType::viscosityCap, "viscosityCap" },
    { regularisationType::minStrainRate, "minStrainRate" },
    { regularisationType::none, "none" },
});

const Foam::Enum<Foam::viscosityModels::muIViscosity::pressureType>
Foam::viscosityModels::muIViscosity::pressureTypeNames
({
    { pressureType::total, "total" },
    { pressureType::granular, "granular" },
});

const Foam::Enum<Foam::viscosityModels::muIViscosity::stencilType>
Foam::viscosityModels::muIViscosity::stencilTypeNames
({
    { stencilType::cell, "cell" },
    { stencilType::face, "face" },
});

const Foam::Enum<Foam::viscosityModels::muIViscosity::interfaceType>
Foam::viscosityModels::muIViscosity::interfaceTypeNames
({
    { interfaceType::mixture, "mixture" },
    { interfaceType::granular, "granular" },
});

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::viscosityModels::muIViscosity::readCommon(const dictionary& dict)
{
    d_ = dimensionedScalar("particleDiameter", dimLength, dict);
    rhoP_ = dimensionedScalar("particleDensity", dimDensity, dict);
    rho_ = dimensionedScalar("rho", dimDensity, dict);
    pMin_ = dimensionedScalar("pMin", dimPressure, dict);
    pName_ = dict.lookupOrDefault<word>("p", "p");
    pressure_ = pressureTypeNames.getOrDefault("pressure", dict, pressureType::total);
    rhoAmbient_ = dimensionedScalar("rhoAmbient", dimDensity, dict.lookupOrDefault<scalar>("rhoAmbient", 0));
    interface_ = interfaceTypeNames.getOrDefault("interfaceViscosity", dict, interfaceType::mixture);
    alphaSmall_ = dict.lookupOrDefault<scalar>("alphaSmall", 0.1);
    alphaName_ = dict.lookupOrDefault<word>("alpha", "alpha." + dict.dictName());
    if (pressure_ == pressureType::granular && rhoAmbient_.value() <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "pressure granular needs rhoAmbient > 0 (the ambient phase's density)" << exit(FatalIOError);
    }
    if (interface_ == interfaceType::granular && !(alphaSmall_ > 0 && alphaSmall_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "alphaSmall " << alphaSmall_ << " must be in (0, 1]" << exit(FatalIOError);
    }
    nuMax_ = dimensionedScalar("nuMax", dimViscosity, dict);
    gammaDotMin_ =
        dimensionedScalar("gammaDotMin", dimless/dimTime, dict.lookupOrDefault<scalar>("gammaDotMin", 0));

    IMin_ = dict.lookupOrDefault<scalar>("IMin", 1e-6);
    stencil_ = stencilTypeNames.getOrDefault("viscosityStencil", dict, stencilType::cell);
    if (stencil_ == stencilType::face && !nuf_.valid())
    {
        nuf_.reset
        (
            new surfaceScalarField
            (
                IOobject("nuf." + dict.dictName(), U_.time().timeName(), U_.db()),
                U_.mesh(),
                dimensionedScalar(dimViscosity, Zero)
            )
        );
    }
    else if (stencil_ == stencilType::cell)
    {
        nuf_.clear();
    }
    regularisation_ =
        regularisationTypeNames.getOrDefault("regularisation", dict, regularisationType::viscosityCap);
    if (regularisation_ == regularisationType::minStrainRate && gammaDotMin_.value() <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "regularisation minStrainRate needs gammaDotMin > 0" << exit(FatalIOError);
    }
    if (d_.value() <= 0 || rhoP_.value() <= 0 || rho_.value() <= 0 || pMin_.value() <= 0 || nuMax_.value() <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "particleDiameter, particleDensity, rho, pMin and nuMax must be > 0" << exit(FatalIOError);
    }
}


void Foam::viscosityModels::muIViscosity::evaluate
(
    const scalarField& gammaDot,
    const scalarField& p,
    const scalarField& alpha,
    scalarField& nu,
    scalarField& I,
    scalarField& mu,
    scalarField& regularised,
    scalarField& C
) const
{
    const scalar d = d_.value(), rhoP = rhoP_.value(), rho = rho_.value();
    const scalar pMin = pMin_.value(), gMin = gammaDotMin_.value();
    forAll(gammaDot, i)
    {
        const scalar pi = max(p[i], pMin);
        scalar g = gammaDot[i];
        bool active = false;
        if (regularisation_ == regularisationType::minStrainRate && g < gMin)
        {
            g = gMin;
            active = true;
        }
        g = max(g, VSMALL);
        const scalar Ii = g*d*sqrt(rhoP/pi);
        const scalar mui = muOf(max(Ii, IMin_));
        if (!(mui > 0))
        {
            FatalErrorInFunction
                << "mu(I) = " << mui << " <= 0 at I = " << max(Ii, IMin_)
                << ": the law's coefficients give no friction there; raise IMin" << exit(FatalError);
        }
        bool capped = false;
        nu[i] = phaseViscosity(mui*pi/(rho*g), alpha[i], capped);
        active = active || capped;
        I[i] = Ii;
        mu[i] = mui;
        regularised[i] = active ? 1 : 0;
        C[i] = wellposednessOf(Ii);
    }
}


void Foam::viscosityModels::muIViscosity::evaluateNu
(
    const scalarField& gammaDot,
    const scalarField& p,
    const scalarField& alpha,
    scalarField& nu
) const
{
    scalarField I(nu.size()), mu(nu.size()), regularised(nu.size()), C(nu.size());
    evaluate(gammaDot, p, alpha, nu, I, mu, regularised, C);
}


void Foam::viscosityModels::muIViscosity::calcFaceNu
(
    const volTensorField& gradU,
    const volScalarField& p,
    const volScalarField& alpha
)
{
    // The face velocity gradient: interpolated, its normal derivative replaced by the compact one.
    const fvMesh& mesh = U_.mesh();
    const surfaceVectorField nf(mesh.Sf()/mesh.magSf());
    surfaceTensorField gradUf(fvc::interpolate(gradU));
    gradUf += nf*(fvc::snGrad(U_) - (nf & gradUf));
    const surfaceScalarField gammaDotf(sqrt(2.0)*mag(symm(gradUf)));
    const surfaceScalarField pf(fvc::interpolate(p));
    const surfaceScalarField alphaf(min(max(fvc::interpolate(alpha), scalar(0)), scalar(1)));
    surfaceScalarField& nuf = nuf_();
    evaluateNu(gammaDotf.primitiveField(), pf.primitiveField(), alphaf.primitiveField(), nuf.primitiveFieldRef());
    forAll(nuf.boundaryField(), patchi)
    {
        if (nuf.boundaryField()[patchi].empty()) continue;
        evaluateNu
        (
            gammaDotf.boundaryField()[patchi], pf.boundaryField()[patchi], alphaf.boundaryField()[patchi],
            nuf.boundaryFieldRef()[patchi]
        );
        limitAtCoulombWall(patchi, nuf.boundaryFieldRef()[patchi], pf.boundaryField()[patchi], alphaf.boundaryField()[patchi]);
    }
}


void Foam::viscosityModels::muIViscosity::limitAtCoulombWall
(
    const label patchi,
    scalarField& nu,
    const scalarField& p,
    const scalarField& alpha
) const
{
    const fvPatchVectorField& Up = U_.boundaryField()[patchi];
    if (isA<coulombWallVelocityFvPatchVectorField>(Up))
    {
        refCast<const coulombWallVelocityFvPatchVectorField>(Up).limitViscosity(nu, p, alpha, rho_.value());
    }
}


Foam::scalar Foam::viscosityModels::muIViscosity::wellposednessOf(const scalar I) const
{
    // The derived class's law, seen by the OpenFOAM-free formula.
    struct Law
    {
        const muIViscosity& model;
        double mu(double x) const { return model.muOf(x); }
        double dmu_dI(double x) const { return model.dmuDIOf(x); }
    };
    const Law law = {*this};
    return rheodrum::muI::wellposedness(law, I);
}


Foam::IOobject Foam::viscosityModels::muIViscosity::writtenField(const word& name, const volVectorField& U)
{
    return IOobject(name, U.time().timeName(), U.db(), IOobject::NO_READ, IOobject::AUTO_WRITE);
}


Foam::scalar Foam::viscosityModels::muIViscosity::phaseViscosity
(
    const scalar nuGranular,
    const scalar alpha,
    bool& capped
) const
{
    // The cap of viscosityCap, and the unavoidable one of the others.
    capped = nuGranular > nuMax_.value();
    const scalar nui = capped ? nuMax_.value() : nuGranular;
    // The mixture weighs this viscosity by alpha: undone for a granular interface.
    return interface_ == interfaceType::granular ? nui/max(alpha, alphaSmall_) : nui;
}


Foam::tmp<Foam::volScalarField> Foam::viscosityModels::muIViscosity::granularPressure() const
{
    if (!U_.db().foundObject<volScalarField>(pName_))
    {
        return tmp<volScalarField>::New
        (
            IOobject("pFloor", U_.time().timeName(), U_.db()),
            U_.mesh(),
            pMin_
        );
    }
    const volScalarField& p = U_.db().lookupObject<volScalarField>(pName_);
    if (pressure_ == pressureType::granular && U_.db().foundObject<volScalarField>("gh"))
    {
        return p - rhoAmbient_*U_.db().lookupObject<volScalarField>("gh");
    }
    return tmp<volScalarField>(p);
}


Foam::tmp<Foam::volScalarField> Foam::viscosityModels::muIViscosity::phaseFraction() const
{
    if (U_.db().foundObject<volScalarField>(alphaName_))
    {
        return tmp<volScalarField>(U_.db().lookupObject<volScalarField>(alphaName_));
    }
    return tmp<volScalarField>::New
    (
        IOobject("alphaOne", U_.time().timeName(), U_.db()), U_.mesh(), dimensionedScalar("one", dimless, 1.0)
    );
}


void Foam::viscosityModels::muIViscosity::calcNu()
{
    // strainRate()'s sqrt(2)|D|, from a gradient the face stencil uses too.
    const volTensorField gradU(fvc::grad(U_));
    const volScalarField gammaDot(sqrt(2.0)*mag(symm(gradU)));
    const tmp<volScalarField> tp(granularPressure());
    const volScalarField& p = tp();
    const tmp<volScalarField> talpha(phaseFraction());
    const volScalarField& alpha = talpha();

    evaluate
    (
        gammaDot.primitiveField(), p.primitiveField(), alpha.primitiveField(),
        nu_.primitiveFieldRef(), I_.primitiveFieldRef(), mu_.primitiveFieldRef(),
        regularised_.primitiveFieldRef(), wellposedness_.primitiveFieldRef()
    );
    forAll(nu_.boundaryField(), patchi)
    {
        evaluate
        (
            gammaDot.boundaryField()[patchi], p.boundaryField()[patchi], alpha.boundaryField()[patchi],
            nu_.boundaryFieldRef()[patchi], I_.boundaryFieldRef()[patchi], mu_.boundaryFieldRef()[patchi],
            regularised_.boundaryFieldRef()[patchi], wellposedness_.boundaryFieldRef()[patchi]
        );
        limitAtCoulombWall(patchi, nu_.boundaryFieldRef()[patchi], p.boundaryField()[patchi], alpha.boundaryField()[patchi]);
    }
    if (stencil_ == stencilType::face)
    {
        calcFaceNu(gradU, p, alpha);
    }
}


// * * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * //

void Foam::viscosityModels::muIViscosity::initialise()
{
    calcNu();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityModels::muIViscosity::muIViscosity
(
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    viscosityModel(name, viscosityProperties, U, phi),
    d_("particleDiameter", dimLength, Zero),
    rhoP_("particleDensity", dimDensity, Zero),
    rho_("rho", dimDensity, Zero),
    pMin_("pMin", dimPressure, Zero),
    pName_("p"),
    pressure_(pressureType::total),
    rhoAmbient_("rhoAmbient", dimDensity, Zero),
    interface_(interfaceType::mixture),
    alphaSmall_(0.1),
    alphaName_(),
    regularisation_(regularisationType::viscosityCap),
    nuMax_("nuMax", dimViscosity, Zero),
    gammaDotMin_("gammaDotMin", dimless/dimTime, Zero),
    IMin_(1e-6),
    stencil_(stencilType::cell),
    nu_(writtenField(name, U), U.mesh(), dimensionedScalar(dimViscosity, Zero)),
    I_(writtenField("I", U), U.mesh(), dimensionedScalar(dimless, Zero)),
    mu_(writtenField("muI", U), U.mesh(), dimensionedScalar(dimless, Zero)),
    regularised_(writtenField("muIRegularised", U), U.mesh(), dimensionedScalar(dimless, Zero)),
    wellposedness_(writtenField("muIWellposedness", U), U.mesh(), dimensionedScalar(dimless, Zero)),
    nuf_()
{
    readCommon(viscosityProperties);
}


// * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * * //

bool Foam::viscosityModels::muIViscosity::read(const dictionary& viscosityProperties)
{
    viscosityModel::read(viscosityProperties);
    readCommon(viscosityProperties);
    return true;
}
