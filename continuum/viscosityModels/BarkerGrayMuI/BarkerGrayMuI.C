/*---------------------------------------------------------------------------*\
    rheodrum: mu(I) viscosity models for OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "BarkerGrayMuI.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(BarkerGrayMuI, 0);
    addToRunTimeSelectionTable(viscosityModel, BarkerGrayMuI, dictionary);
}
}


void Foam::viscosityModels::BarkerGrayMuI::readCoeffs()
{
    coeffs_ = viscosityProperties_.optionalSubDict(typeName + "Coeffs");
    mu1_ = coeffs_.get<scalar>("mu1");
    mu2_ = coeffs_.get<scalar>("mu2");
    I0_ = coeffs_.get<scalar>("I0");
    muInf_ = coeffs_.get<scalar>("muInf");
    alpha_ = coeffs_.get<scalar>("alpha");
    law_ = rheodrum::muI::BarkerGrayLaw::make(mu1_, mu2_, I0_, muInf_, alpha_);
}


Foam::viscosityModels::BarkerGrayMuI::BarkerGrayMuI
(
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    muIViscosity(name, viscosityProperties, U, phi),
    law_()
{
    readCoeffs();
    initialise();
}


bool Foam::viscosityModels::BarkerGrayMuI::read(const dictionary& viscosityProperties)
{
    muIViscosity::read(viscosityProperties);
    readCoeffs();
    return true;
}
