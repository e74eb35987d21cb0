/*---------------------------------------------------------------------------*\
    rheodrum: mu(I) viscosity models for OpenFOAM v1912

Class
    Foam::viscosityModels::muILaw

Description
    A mu(I) viscosity model for one friction law: muIViscosity with the law's coefficients
    read from <TypeName>Coeffs. Each law (JopMuI, daCruzMuI, logLinearMuI, BarkerGrayMuI; see
    muIModels.H) is an instance whose Traits name the law of continuum/muI/MuILaws.hpp and read
    its coefficients.

SourceFiles
    makeMuIModels.C
\*---------------------------------------------------------------------------*/

#ifndef muILaw_H
#define muILaw_H

#include "muIViscosity.H"

namespace Foam
{
namespace viscosityModels
{

template<class Traits>
class muILaw
:
    public muIViscosity
{
    // Private data

        typename Traits::law law_;

    void readCoeffs()
    {
        law_ = Traits::read(viscosityProperties_.optionalSubDict(typeName + "Coeffs"));
    }

protected:

    virtual scalar muOf(const scalar I) const { return law_.mu(I); }
    virtual scalar dmuDIOf(const scalar I) const { return law_.dmu_dI(I); }

public:

    typedef typename Traits::law lawType;

    //- Runtime type information (the name is the law's, given where it is registered)
    TypeName("muILaw");

    muILaw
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

    virtual ~muILaw() = default;

    virtual bool read(const dictionary& viscosityProperties)
    {
        muIViscosity::read(viscosityProperties);
        readCoeffs();
        return true;
    }
};

} // End namespace viscosityModels
} // End namespace Foam

#endif
