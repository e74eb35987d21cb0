/*---------------------------------------------------------------------------*\
    rheodrum: mu(I) viscosity models for OpenFOAM v1912

Class
    Foam::viscosityModels::logLinearMuI

Description
    Log-linear: mu = c + d ln(I) + e I.

    \verbatim
        transportModel  logLinearMuI;
        logLinearMuICoeffs { c 0.5; d 0.03; e 0.2; }
    \endverbatim
    plus the entries of muIViscosity. The law itself is continuum/muI/MuILaws.hpp.

SourceFiles
    logLinearMuI.C
\*---------------------------------------------------------------------------*/

#ifndef logLinearMuI_H
#define logLinearMuI_H

#include "muIViscosity.H"
#include "MuILaws.hpp"

namespace Foam
{
namespace viscosityModels
{

class logLinearMuI
:
    public muIViscosity
{
    // Private data

        dictionary coeffs_;
        scalar c_;
        scalar d_;
        scalar e_;
        rheodrum::muI::LogLinearLaw law_;

    void readCoeffs();

protected:

    virtual scalar muOf(const scalar I) const { return law_.mu(I); }
    virtual scalar dmuDIOf(const scalar I) const { return law_.dmu_dI(I); }

public:

    //- Runtime type information
    TypeName("logLinearMuI");

    logLinearMuI
    (
        const word& name,
        const dictionary& viscosityProperties,
        const volVectorField& U,
        const surfaceScalarField& phi
    );

    virtual ~logLinearMuI() = default;

    virtual bool read(const dictionary& viscosityProperties);
};

} // End namespace viscosityModels
} // End namespace Foam

#endif
