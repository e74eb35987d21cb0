/*---------------------------------------------------------------------------*\
    rheodrum: mu(I) viscosity models for OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "JopMuI.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(JopMuI, 0);
    addToRunTimeSelectionTable(viscosityModel, JopMuI, dictionary);
}
}


void Foam::viscosityModels::JopMuI::readCoeffs()
{
    coeffs_ = viscosityProperties_.optionalSubDict(typeName + "Coeffs");
    mu1_ = coeffs_.get<scalar>("mu1");
    mu2_ = coeffs_.get<scalar>("mu2");
    I0_ = coeffs_.get<scalar>("I0");
    law_ = rheodrum::muI::JopLaw{mu1_, mu2_, I0_};
}


Foam::viscosityModels::JopMuI::JopMuI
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


bool Foam::viscosityModels::JopMuI::read(const dictionary& viscosityProperties)
{
    muIViscosity::read(viscosityProperties);
    readCoeffs();
    return true;
}
