/*---------------------------------------------------------------------------*\
    rheodrum: mu(I) viscosity models for OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "logLinearMuI.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(logLinearMuI, 0);
    addToRunTimeSelectionTable(viscosityModel, logLinearMuI, dictionary);
}
}


void Foam::viscosityModels::logLinearMuI::readCoeffs()
{
    coeffs_ = viscosityProperties_.optionalSubDict(typeName + "Coeffs");
    c_ = coeffs_.get<scalar>("c");
    d_ = coeffs_.get<scalar>("d");
    e_ = coeffs_.get<scalar>("e");
    law_ = rheodrum::muI::LogLinearLaw{c_, d_, e_};
}


Foam::viscosityModels::logLinearMuI::logLinearMuI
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


bool Foam::viscosityModels::logLinearMuI::read(const dictionary& viscosityProperties)
{
    muIViscosity::read(viscosityProperties);
    readCoeffs();
    return true;
}
