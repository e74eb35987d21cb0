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
    makeMuIModels.C
\*---------------------------------------------------------------------------*/

#ifndef muIModels_H
#define muIModels_H

#include "muILaw.H"
#include "MuILaws.hpp"

namespace Foam
{
namespace viscosityModels
{

// A law of MuILaws.hpp read from its <name>Coeffs dictionary: its coefficients by their names,
// in the law's order.
template<class Law>
struct muILawTraits
{
    typedef Law law;
    static law read(const dictionary& d)
    {
        double c[Law::coefficients];
        for (std::size_t k = 0; k < Law::coefficients; ++k)
        {
            c[k] = d.get<scalar>(Law::coefficient(k));
        }
        return Law::from(c);
    }
};

typedef muILaw<muILawTraits<rheodrum::muI::JopLaw> > JopMuI;
typedef muILaw<muILawTraits<rheodrum::muI::DaCruzLaw> > daCruzMuI;
typedef muILaw<muILawTraits<rheodrum::muI::LogLinearLaw> > logLinearMuI;
typedef muILaw<muILawTraits<rheodrum::muI::BarkerGrayLaw> > BarkerGrayMuI;

} // End namespace viscosityModels
} // End namespace Foam

#endif
