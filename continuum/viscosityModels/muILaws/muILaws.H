/*---------------------------------------------------------------------------*\
    rheodrum: mu(I) viscosity models for OpenFOAM v1912

Typedefs
    Foam::viscosityModels::JopMuI, daCruzMuI, logLinearMuI, BarkerGrayMuI

Description
    The four friction laws as viscosity models (plus the entries of muIViscosity):

    \verbatim
        transportModel  JopMuI;         // Jop et al. (2006): mu1 + (mu2 - mu1)/(I0/I + 1)
        JopMuICoeffs        { mu1 0.38; mu2 0.64; I0 0.279; }

        transportModel  daCruzMuI;      // da Cruz et al. (2005): muMin + b I
        daCruzMuICoeffs     { muMin 0.25; b 1.1; }

        transportModel  logLinearMuI;   // c + d ln(I) + e I
        logLinearMuICoeffs  { c 0.5; d 0.03; e 0.2; }

        transportModel  BarkerGrayMuI;  // Barker & Gray (2017), partially regularised Jop
        BarkerGrayMuICoeffs { mu1 0.38; mu2 0.64; I0 0.279; muInf 0.05; alpha 1.9; }
    \endverbatim

    The laws themselves are continuum/muI/MuILaws.hpp.

SourceFiles
    makeMuILaws.C
\*---------------------------------------------------------------------------*/

#ifndef muILaws_H
#define muILaws_H

#include "muILaw.H"
#include "MuILaws.hpp"

namespace Foam
{
namespace viscosityModels
{

struct JopMuITraits
{
    typedef rheodrum::muI::JopLaw law;
    static law read(const dictionary& d)
    {
        return law{d.get<scalar>("mu1"), d.get<scalar>("mu2"), d.get<scalar>("I0")};
    }
};

struct daCruzMuITraits
{
    typedef rheodrum::muI::DaCruzLaw law;
    static law read(const dictionary& d)
    {
        return law{d.get<scalar>("muMin"), d.get<scalar>("b")};
    }
};

struct logLinearMuITraits
{
    typedef rheodrum::muI::LogLinearLaw law;
    static law read(const dictionary& d)
    {
        return law{d.get<scalar>("c"), d.get<scalar>("d"), d.get<scalar>("e")};
    }
};

struct BarkerGrayMuITraits
{
    typedef rheodrum::muI::BarkerGrayLaw law;
    static law read(const dictionary& d)
    {
        return law::make
        (
            d.get<scalar>("mu1"), d.get<scalar>("mu2"), d.get<scalar>("I0"),
            d.get<scalar>("muInf"), d.get<scalar>("alpha")
        );
    }
};

typedef muILaw<JopMuITraits> JopMuI;
typedef muILaw<daCruzMuITraits> daCruzMuI;
typedef muILaw<logLinearMuITraits> logLinearMuI;
typedef muILaw<BarkerGrayMuITraits> BarkerGrayMuI;

} // End namespace viscosityModels
} // End namespace Foam

#endif
