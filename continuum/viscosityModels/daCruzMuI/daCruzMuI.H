/*---------------------------------------------------------------------------*\
    rheodrum: mu(I) viscosity models for OpenFOAM v1912

Class
    Foam::viscosityModels::daCruzMuI

Description
    da Cruz et al. (2005): mu = muMin + b I.

    \verbatim
        transportModel  daCruzMuI;
        daCruzMuICoeffs { muMin 0.25; b 1.1; }
    \endverbatim
    plus the entries of muIViscosity. The law itself is continuum/muI/MuILaws.hpp.

SourceFiles
    daCruzMuI.C
\*---------------------------------------------------------------------------*/

#ifndef daCruzMuI_H
#define daCruzMuI_H

#include "muIViscosity.H"
#include "MuILaws.hpp"

namespace Foam
{
namespace viscosityModels
{

class daCruzMuI
:
    public muIViscosity
{
    // Private data

        dictionary coeffs_;
        scalar muMin_;
        scalar b_;
        rheodrum::muI::DaCruzLaw law_;

    void readCoeffs();

protected:

    virtual scalar muOf(const scalar I) const { return law_.mu(I); }
    virtual scalar dmuDIOf(const scalar I) const { return law_.dmu_dI(I); }

public:

    //- Runtime type information
    TypeName("daCruzMuI");

    daCruzMuI
    (
        const word& name,
        const dictionary& viscosityProperties,
        const volVectorField& U,
        const surfaceScalarField& phi
    );

    virtual ~daCruzMuI() = default;

    virtual bool read(const dictionary& viscosityProperties);
};

} // End namespace viscosityModels
} // End namespace Foam

#endif
