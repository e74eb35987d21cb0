/*---------------------------------------------------------------------------*\
    rheodrum: mu(I) viscosity models for OpenFOAM v1912

Class
    Foam::viscosityModels::BarkerGrayMuI

Description
    Barker & Gray (2017) partially regularised Jop law: sqrt(alpha/ln(A/I)) below
    I1N (the lower root of C), (mu1 I0 + mu2 I + muInf I^2)/(I0 + I) above; A makes mu continuous.

    \verbatim
        transportModel  BarkerGrayMuI;
        BarkerGrayMuICoeffs { mu1 0.38; mu2 0.64; I0 0.279; muInf 0.05; alpha 1.9; }
    \endverbatim
    plus the entries of muIViscosity. The law itself is continuum/muI/MuILaws.hpp.

SourceFiles
    BarkerGrayMuI.C
\*---------------------------------------------------------------------------*/

#ifndef BarkerGrayMuI_H
#define BarkerGrayMuI_H

#include "muIViscosity.H"
#include "MuILaws.hpp"

namespace Foam
{
namespace viscosityModels
{

class BarkerGrayMuI
:
    public muIViscosity
{
    // Private data

        dictionary coeffs_;
        scalar mu1_;
        scalar mu2_;
        scalar I0_;
        scalar muInf_;
        scalar alpha_;
        rheodrum::muI::BarkerGrayLaw law_;

    void readCoeffs();

protected:

    virtual scalar muOf(const scalar I) const { return law_.mu(I); }
    virtual scalar dmuDIOf(const scalar I) const { return law_.dmu_dI(I); }

public:

    //- Runtime type information
    TypeName("BarkerGrayMuI");

    BarkerGrayMuI
    (
        const word& name,
        const dictionary& viscosityProperties,
        const volVectorField& U,
        const surfaceScalarField& phi
    );

    virtual ~BarkerGrayMuI() = default;

    virtual bool read(const dictionary& viscosityProperties);
};

} // End namespace viscosityModels
} // End namespace Foam

#endif
