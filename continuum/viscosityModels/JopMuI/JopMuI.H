/*---------------------------------------------------------------------------*\
    rheodrum: mu(I) viscosity models for OpenFOAM v1912

Class
    Foam::viscosityModels::JopMuI

Description
    Jop et al. (2006): mu = mu1 + (mu2 - mu1)/(I0/I + 1).

    \verbatim
        transportModel  JopMuI;
        JopMuICoeffs { mu1 0.38; mu2 0.64; I0 0.279; }
    \endverbatim
    plus the entries of muIViscosity. The law itself is continuum/muI/MuILaws.hpp.

SourceFiles
    JopMuI.C
\*---------------------------------------------------------------------------*/

#ifndef JopMuI_H
#define JopMuI_H

#include "muIViscosity.H"
#include "MuILaws.hpp"

namespace Foam
{
namespace viscosityModels
{

class JopMuI
:
    public muIViscosity
{
    // Private data

        dictionary coeffs_;
        scalar mu1_;
        scalar mu2_;
        scalar I0_;
        rheodrum::muI::JopLaw law_;

    void readCoeffs();

protected:

    virtual scalar muOf(const scalar I) const { return law_.mu(I); }
    virtual scalar dmuDIOf(const scalar I) const { return law_.dmu_dI(I); }

public:

    //- Runtime type information
    TypeName("JopMuI");

    JopMuI
    (
        const word& name,
        const dictionary& viscosityProperties,
        const volVectorField& U,
        const surfaceScalarField& phi
    );

    virtual ~JopMuI() = default;

    virtual bool read(const dictionary& viscosityProperties);
};

} // End namespace viscosityModels
} // End namespace Foam

#endif
