/*---------------------------------------------------------------------------*\
    rheodrum: mu(I) viscosity models for OpenFOAM v1912

Class
    Foam::viscosityModels::nonlocalFluidity

Description
    Non-local granular fluidity (Kamrin & Koval 2012, Henann & Kamrin 2013, 2014): the
    viscosity is eta = p/g, the fluidity g = |gammaDot|/mu [1/s] a field solved implicitly at
    every correct() with the boundary conditions of its own file (0/fluidity). The law is
    rheodrum::muI::NonlocalFluidityLaw (continuum/muI/MuILaws.hpp): its local limit is
    mu = muS + b I, b = (mu2 - muS)/I0, its cooperativity length xi = A d/sqrt|mu - muS|.

    The forms are written in the velocity: with mu = |gammaDot|/g and t0 = d sqrt(rhoP/p),
    I = |gammaDot| t0,

      dynamic (2014), t0 dg/dt = A^2 d^2 lap(g) - (muS - mu) g - b mu t0 g^2, becomes
          t0 dg/dt = A^2 d^2 lap(g) - (muS + b I) g + |gammaDot|,
      linear in g for the given velocity: the local limit g = |gammaDot|/(muS + b I) is the
      local law, and no fixed point mu = |gammaDot|/g_old is iterated. With localLaw Jop the
      sink is mu_Jop(I) g (mu1 = muS): the local limit is the Jop law, the linearisation about
      g = 0 (h_stop) is unchanged;

      steady (2013), A^2 d^2 lap(g) = |mu - muS| (g - g_loc):
          A^2 d^2 lap(g) = muS g - |gammaDot|                        where mu <= muS,
          A^2 d^2 lap(g) = (mu - muS) ((1 + muS/(b I)) g - |gammaDot|/(b I))   where mu > muS,
      mu - muS and the branch from the last fluidity (the local limit does not depend on it);
      under-relaxed by relaxationFactors { equations { fluidity ...; } } if given.

    The free surface (zero flux of fluidity): the fluidity diffuses within the bed's interior,
    the cells whose face neighbours are all at least half granular; the surface cells next to
    it take the fluidity of their interior neighbours (ghost cells of a zero-flux boundary);
    cells further out keep their local equation. Measured on a thin layer (verification
    nonlocal-fluidity): letting the fluidity diffuse into the air makes the air's vanishing
    fluidity act as g = 0 on the surface; letting the surface cells solve their own equation
    (their strain rate, a central difference across the interface, is about half the bed's)
    makes a rigid lid that grows downwards; either stops layers thicker than h_stop. The cap nuMax limits eta = p/g where g is small (muIRegularised 1 there).

Usage
    The entries of muIViscosity, except regularisation minStrainRate (the cap is the
    regularisation here), and:
    \table
        Property               | Description                                  | Required | Default
        transportModel         | nonlocalFluidity                             | yes      |
        fluidityForm           | dynamic or steady                            | no       | dynamic
        localLaw               | linear (mu = muS + b I) or Jop (dynamic form only) | no | linear
        fluidity               | name of the fluidity field                   | no       | fluidity
        nonlocalFluidityCoeffs | muS, mu2, I0 (the local Jop law's) and A     | yes      |
    \endtable

    Example:
    \verbatim
    granular
    {
        transportModel     nonlocalFluidity;
        particleDiameter   0.003;
        particleDensity    2500;
        rho                1500;
        pMin               1;
        nuMax              100;
        fluidityForm       dynamic;
        nonlocalFluidityCoeffs { muS 0.3819; mu2 0.6435; I0 0.278; A 0.48; }
    }
    \endverbatim

    Boundary conditions of 0/fluidity (read if present; else zeroGradient on every patch):
    zeroGradient (no flux: a driven wall whose neighbours keep the fluidity their stress gives
    them) or fixedValue 0 (a rough base where a thin layer can stop). The viscosity on a wall
    face uses the mean of the wall's and the wall cell's fluidity.

    Written fields: fluidity, localFluidity (g_loc of the stress ratio and the pressure), I,
    muI (the stress ratio eta |gammaDot|/p), muIRegularised and muIWellposedness (C(I) of the
    local limit: the non-local equations' short waves are bounded, docs/stability.md).

SourceFiles
    nonlocalFluidity.C
\*---------------------------------------------------------------------------*/

#ifndef nonlocalFluidity_H
#define nonlocalFluidity_H

#include "muIViscosity.H"
#include "fvMatricesFwd.H"
#include "surfaceFieldsFwd.H"
#include "MuILaws.hpp"

namespace Foam
{
namespace viscosityModels
{

class nonlocalFluidity
:
    public muIViscosity
{
public:

    enum class formType { steady, dynamic };
    enum class localLawType { linear, Jop };

    static const Enum<formType> formTypeNames;
    static const Enum<localLawType> localLawTypeNames;

private:

    // Private data

        rheodrum::muI::NonlocalFluidityLaw law_;
        formType form_;
        localLawType localLaw_;
        volScalarField g_;
        volScalarField gLoc_;

    // Private Member Functions

        void readCoeffs();

        //- 1 in the bed's interior: cells whose face neighbours and themselves are >= half
        //  granular; 0 elsewhere
        static tmp<volScalarField> bedInterior(const volScalarField& alpha);

        //- The cells next to the interior, outside it, and the largest fluidity of their
        //  interior neighbours
        void fluidityFromTheBed(const volScalarField& interior, labelList& cells, scalarList& values) const;

        //- The local law's friction at each cell's I (the dynamic form's sink)
        tmp<volScalarField::Internal> localFriction(const volScalarField& I) const;

        //- The fluidity equation of the form, for the velocity's strain rate
        tmp<fvScalarMatrix> fluidityEquation
        (
            const volScalarField& gammaDot,
            const volScalarField& I,
            const volScalarField& t0,
            const surfaceScalarField& diffusivity
        );

        //- nu and the written fields from the fluidity as it is, at the strain rate and the
        //  (floored) pressure of I
        void updateViscosity(const volScalarField& gammaDot, const volScalarField& p);

        //- nu and the written fields from the fluidity on a set of values
        void evaluate
        (
            const scalarField& g,
            const scalarField& gammaDot,
            const scalarField& p,
            const scalarField& alpha,
            scalarField& nu,
            scalarField& I,
            scalarField& mu,
            scalarField& gLoc,
            scalarField& regularised,
            scalarField& C
        ) const;

protected:

    //- The local law: linear (Henann & Kamrin) or the Jop law on the same coefficients
    virtual scalar muOf(const scalar I) const
    {
        return localLaw_ == localLawType::Jop ? law_.jop().mu(I) : law_.mu(I);
    }
    virtual scalar dmuDIOf(const scalar I) const
    {
        return localLaw_ == localLawType::Jop ? law_.jop().dmu_dI(I) : law_.dmu_dI(I);
    }

    virtual void calcNu();

public:

    //- Runtime type information (the law's name)
    TypeName("nonlocalFluidity");

    // Constructors

        nonlocalFluidity
        (
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi
        );

    //- Destructor
    virtual ~nonlocalFluidity() = default;

    // Member Functions

        const volScalarField& fluidity() const
        {
            return g_;
        }

        virtual bool read(const dictionary& viscosityProperties);
};

} // End namespace viscosityModels
} // End namespace Foam

#endif
