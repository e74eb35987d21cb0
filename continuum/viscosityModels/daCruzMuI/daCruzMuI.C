/*---------------------------------------------------------------------------*\
    rheodrum: mu(I) viscosity models for OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "daCruzMuI.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(daCruzMuI, 0);
    addToRunTimeSelectionTable(viscosityModel, daCruzMuI, dictionary);
}
}


void Foam::viscosityModels::daCruzMuI::readCoeffs()
{
    coeffs_ = viscosityProperties_.optionalSubDict(typeName + "Coeffs");
    muMin_ = coeffs_.get<scalar>("muMin");
    b_ = coeffs_.get<scalar>("b");
    law_ = rheodrum::muI::DaCruzLaw{muMin_, b_};
}


Foam::viscosityModels::daCruzMuI::daCruzMuI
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


bool Foam::viscosityModels::daCruzMuI::read(const dictionary& viscosityProperties)
{
    muIViscosity::read(viscosityProperties);
    readCoeffs();
    return true;
}
