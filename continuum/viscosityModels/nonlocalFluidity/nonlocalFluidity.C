/*---------------------------------------------------------------------------*\
    rheodrum: mu(I) viscosity models for OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "nonlocalFluidity.H"
#include "muIModels.H"
#include "addToRunTimeSelectionTable.H"
#include "zeroGradientFvPatchFields.H"
#include "fvm.H"
#include "localMin.H"

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(nonlocalFluidity, 0);
    addToRunTimeSelectionTable(viscosityModel, nonlocalFluidity, dictionary);
}
}

const Foam::Enum<Foam::viscosityModels::nonlocalFluidity::localLawType>
Foam::viscosityModels::nonlocalFluidity::localLawTypeNames
({
    { localLawType::linear, "linear" },
    { localLawType::Jop, "Jop" },
});

const Foam::Enum<Foam::viscosityModels::nonlocalFluidity::formType>
Foam::viscosityModels::nonlocalFluidity::formTypeNames
({
    { formType::steady, "steady" },
    { formType::dynamic, "dynamic" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::viscosityModels::nonlocalFluidity::readCoeffs()
{
    const dictionary& coeffs = viscosityProperties_.optionalSubDict(typeName + "Coeffs");
    law_ = muILawTraits<rheodrum::muI::NonlocalFluidityLaw>::read(coeffs);
    if (!(law_.mu_s > 0 && law_.mu2 > law_.mu_s && law_.I0 > 0 && law_.A >= 0))
    {
        FatalIOErrorInFunction(coeffs)
            << "needs muS > 0, mu2 > muS, I0 > 0 and A >= 0; got muS " << law_.mu_s << ", mu2 " << law_.mu2
            << ", I0 " << law_.I0 << ", A " << law_.A << exit(FatalIOError);
    }
    if (stencil_ == stencilType::face)
    {
        FatalIOErrorInFunction(viscosityProperties_)
            << "viscosityStencil face is not available for nonlocalFluidity (its viscosity is the"
            << " fluidity's, at cells): use cell" << exit(FatalIOError);
    }
    form_ = formTypeNames.getOrDefault("fluidityForm", viscosityProperties_, formType::dynamic);
    localLaw_ = localLawTypeNames.getOrDefault("localLaw", viscosityProperties_, localLawType::linear);
    if (localLaw_ == localLawType::Jop && form_ == formType::steady)
    {
        FatalIOErrorInFunction(viscosityProperties_)
            << "localLaw Jop needs fluidityForm dynamic: the steady form in the velocity is written for "
            << "the linear local law (with Jop it would iterate g <- g_loc(gammaDot/g), unstable at low I)"
            << exit(FatalIOError);
    }
    if (regularisation_ == regularisationType::minStrainRate)
    {
        FatalIOErrorInFunction(viscosityProperties_)
            << "regularisation minStrainRate is not one of nonlocalFluidity's: viscosityCap or none "
            << "(nuMax caps p/g where the fluidity vanishes)" << exit(FatalIOError);
    }
}


Foam::tmp<Foam::volScalarField> Foam::viscosityModels::nonlocalFluidity::bedInterior
(
    const volScalarField& alpha
)
{
    // The smallest phase fraction of each cell and its face neighbours, then 1 where >= 0.5.
    tmp<volScalarField> tinterior(new volScalarField("bedInterior", alpha));
    scalarField& around = tinterior.ref().primitiveFieldRef();
    const labelUList& owner = alpha.mesh().owner();
    const labelUList& neighbour = alpha.mesh().neighbour();
    forAll(owner, facei)
    {
        around[owner[facei]] = min(around[owner[facei]], alpha[neighbour[facei]]);
        around[neighbour[facei]] = min(around[neighbour[facei]], alpha[owner[facei]]);
    }
    forAll(alpha.boundaryField(), patchi)
    {
        const fvPatchScalarField& ab = alpha.boundaryField()[patchi];
        if (ab.coupled())
        {
            const scalarField across(ab.patchNeighbourField());
            const labelUList& cells = ab.patch().faceCells();
            forAll(cells, i)
            {
                around[cells[i]] = min(around[cells[i]], across[i]);
            }
        }
    }
    forAll(around, celli)
    {
        around[celli] = around[celli] >= 0.5 ? 1 : 0;
    }
    tinterior.ref().correctBoundaryConditions();
    return tinterior;
}


void Foam::viscosityModels::nonlocalFluidity::fluidityFromTheBed
(
    const volScalarField& interior,
    labelList& cells,
    scalarList& values
) const
{
    // Each cell outside the interior next to it: the largest fluidity of its interior neighbours.
    scalarField fromBed(interior.size(), -1);
    const labelUList& owner = interior.mesh().owner();
    const labelUList& neighbour = interior.mesh().neighbour();
    forAll(owner, facei)
    {
        const label o = owner[facei], n = neighbour[facei];
        if (interior[o] > 0.5 && interior[n] < 0.5) fromBed[n] = max(fromBed[n], g_[o]);
        if (interior[n] > 0.5 && interior[o] < 0.5) fromBed[o] = max(fromBed[o], g_[n]);
    }
    forAll(interior.boundaryField(), patchi)
    {
        const fvPatchScalarField& ib = interior.boundaryField()[patchi];
        if (ib.coupled())
        {
            const scalarField interiorAcross(ib.patchNeighbourField());
            const scalarField gAcross(g_.boundaryField()[patchi].patchNeighbourField());
            const labelUList& faceCells = ib.patch().faceCells();
            forAll(faceCells, i)
            {
                const label c = faceCells[i];
                if (interior[c] < 0.5 && interiorAcross[i] > 0.5) fromBed[c] = max(fromBed[c], gAcross[i]);
            }
        }
    }
    DynamicList<label> dynCells;
    DynamicList<scalar> dynValues;
    forAll(fromBed, celli)
    {
        if (fromBed[celli] >= 0)
        {
            dynCells.append(celli);
            dynValues.append(fromBed[celli]);
        }
    }
    cells.transfer(dynCells);
    values.transfer(dynValues);
}


Foam::tmp<Foam::volScalarField::Internal> Foam::viscosityModels::nonlocalFluidity::localFriction
(
    const volScalarField& I
) const
{
    tmp<volScalarField::Internal> tmu
    (
        new volScalarField::Internal(IOobject("localFriction", I.time().timeName(), I.db()), I.mesh(), dimless)
    );
    forAll(I, i)
    {
        tmu.ref()[i] = muOf(max(I[i], IMin_));
    }
    return tmu;
}


Foam::tmp<Foam::fvScalarMatrix> Foam::viscosityModels::nonlocalFluidity::fluidityEquation
(
    const volScalarField& gammaDot,
    const volScalarField& I,
    const volScalarField& t0,
    const surfaceScalarField& diffusivity
)
{
    const scalar muS = law_.mu_s, b = law_.b();
    if (form_ == formType::dynamic)
    {
        return
        (
            t0()*fvm::ddt(g_) - fvm::laplacian(diffusivity, g_) + fvm::Sp(localFriction(I), g_)
         ==
            gammaDot
        );
    }
    volScalarField::Internal sink(IOobject("fluiditySink", I.time().timeName(), I.db()), I.mesh(), dimless);
    volScalarField::Internal source(IOobject("fluiditySource", I.time().timeName(), I.db()), I.mesh(), dimless/dimTime);
    forAll(sink, i)
    {
        const scalar bI = b*max(I[i], IMin_);
        if (gammaDot[i] > muS*g_[i])
        {
            // mu - muS, at most 1 (where g is still zero): the local limit does not depend on it.
            const scalar excess = gammaDot[i] < (muS + 1)*g_[i] ? gammaDot[i]/g_[i] - muS : 1;
            sink[i] = excess*(1 + muS/bI);
            source[i] = excess*gammaDot[i]/bI;
        }
        else
        {
            sink[i] = muS;
            source[i] = gammaDot[i];
        }
    }
    // Written with a positive diagonal, as relax() assumes.
    return fvm::Sp(sink, g_) - fvm::laplacian(diffusivity, g_) == source;
}


void Foam::viscosityModels::nonlocalFluidity::evaluate
(
    const scalarField& g,
    const scalarField& gammaDot,
    const scalarField& p,
    const scalarField& alpha,
    scalarField& nu,
    scalarField& I,
    scalarField& mu,
    scalarField& gLoc,
    scalarField& regularised,
    scalarField& C
) const
{
    const scalar d = d_.value(), rhoP = rhoP_.value(), rho = rho_.value(), nuMax = nuMax_.value();
    forAll(g, i)
    {
        const scalar nuGranular = p[i]/(rho*max(g[i], VSMALL));
        bool capped = false;
        nu[i] = phaseViscosity(nuGranular, alpha[i], capped);
        I[i] = gammaDot[i]*d*sqrt(rhoP/p[i]);
        mu[i] = rho*min(nuGranular, nuMax)*gammaDot[i]/p[i];
        const scalar Iloc =
            localLaw_ == localLawType::Jop ? law_.jop().inertial_number(mu[i]) : law_.local_inertial_number(mu[i]);
        gLoc[i] = mu[i] > 0 ? min(Iloc*sqrt(p[i]/rhoP)/(d*mu[i]), GREAT) : 0;
        regularised[i] = capped ? 1 : 0;
        C[i] = wellposednessOf(max(I[i], IMin_));
    }
}


void Foam::viscosityModels::nonlocalFluidity::updateViscosity
(
    const volScalarField& gammaDot,
    const volScalarField& p
)
{
    const tmp<volScalarField> talpha(phaseFraction());
    const volScalarField& alpha = talpha();
    evaluate
    (
        g_.primitiveField(), gammaDot.primitiveField(), p.primitiveField(), alpha.primitiveField(),
        nu_.primitiveFieldRef(), I_.primitiveFieldRef(), mu_.primitiveFieldRef(), gLoc_.primitiveFieldRef(),
        regularised_.primitiveFieldRef(), wellposedness_.primitiveFieldRef()
    );
    forAll(nu_.boundaryField(), patchi)
    {
        const fvPatchScalarField& gb = g_.boundaryField()[patchi];
        // A wall face's fluidity: the mean over the half cell between the wall and its centre.
        scalarField gFace(gb);
        if (!gb.coupled())
        {
            gFace = 0.5*(gb + gb.patchInternalField());
        }
        evaluate
        (
            gFace, gammaDot.boundaryField()[patchi], p.boundaryField()[patchi], alpha.boundaryField()[patchi],
            nu_.boundaryFieldRef()[patchi], I_.boundaryFieldRef()[patchi], mu_.boundaryFieldRef()[patchi],
            gLoc_.boundaryFieldRef()[patchi], regularised_.boundaryFieldRef()[patchi],
            wellposedness_.boundaryFieldRef()[patchi]
        );
        limitAtCoulombWall(patchi, nu_.boundaryFieldRef()[patchi], p.boundaryField()[patchi], alpha.boundaryField()[patchi]);
    }
}


void Foam::viscosityModels::nonlocalFluidity::calcNu()
{
    const volScalarField gammaDot(strainRate());
    const volScalarField p(max(granularPressure(), pMin_));
    {
        const volScalarField t0(d_*sqrt(rhoP_/p));
        const volScalarField I(gammaDot*t0);
        // The fluidity diffuses within the bed's interior (cells whose face neighbours are all at
        // least half granular); no flux leaves it (the free surface: dg/dn = 0). The surface
        // cells next to it take the fluidity of their interior neighbours, as ghost cells of a
        // zero-flux boundary: their own strain rate, a central difference across the interface,
        // is about half the bed's, and their own equation would make a rigid lid grow downwards.
        const volScalarField interior(bedInterior(phaseFraction()));
        const surfaceScalarField diffusivity(sqr(law_.A*d_)*localMin<scalar>(U_.mesh()).interpolate(interior));
        tmp<fvScalarMatrix> tgEqn(fluidityEquation(gammaDot, I, t0, diffusivity));
        labelList surfaceCells;
        scalarList surfaceValues;
        fluidityFromTheBed(interior, surfaceCells, surfaceValues);
        tgEqn.ref().setValues(surfaceCells, surfaceValues);
        tgEqn.ref().relax();
        tgEqn.ref().solve();
        g_.max(dimensionedScalar(g_.dimensions(), Zero));
    }
    updateViscosity(gammaDot, p);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityModels::nonlocalFluidity::nonlocalFluidity
(
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    muIViscosity(name, viscosityProperties, U, phi),
    law_(rheodrum::muI::NonlocalFluidityLaw::literature()),
    form_(formType::dynamic),
    localLaw_(localLawType::linear),
    g_
    (
        IOobject
        (
            viscosityProperties.lookupOrDefault<word>("fluidity", "fluidity"),
            U.time().timeName(),
            U.db(),
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        U.mesh(),
        dimensionedScalar(dimless/dimTime, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    gLoc_(writtenField("localFluidity", U), U.mesh(), dimensionedScalar(dimless/dimTime, Zero))
{
    readCoeffs();
    // The viscosity of the fluidity read (or zero); the first correct() solves for it.
    updateViscosity(strainRate(), max(granularPressure(), pMin_));
}


// * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * * //

bool Foam::viscosityModels::nonlocalFluidity::read(const dictionary& viscosityProperties)
{
    muIViscosity::read(viscosityProperties);
    readCoeffs();
    return true;
}
