/*---------------------------------------------------------------------------*\
    rheodrum: mu(I) viscosity models for OpenFOAM v1912

Class
    Foam::viscosityModels::muIViscosity

Description
    Base of the mu(I) viscosity models (Jop et al. 2006): eta = mu(I) p / |gammaDot|,
    I = |gammaDot| d sqrt(rhoP/p), nu = eta/rho with rho the phase's (bulk) density and
    rhoP the particle density. |gammaDot| = strainRate() = sqrt(2)|D|. The law mu(I) is the
    derived class's, from continuum/muI/MuILaws.hpp.

    Entries, in the phase's dictionary:
    \verbatim
        particleDiameter  0.003;   // d [m]
        particleDensity   2500;    // rhoP [kg/m3]
        rho               1500;    // bulk density phi rhoP [kg/m3] (also read by the mixture)
        pMin              1;       // pressure floor [Pa]
        p                 p;       // name of the pressure field (total pressure, Pa)
        regularisation    viscosityCap;   // viscosityCap | minStrainRate | none
        nuMax             1;       // [m2/s]: the cap (for "none", the unavoidable cap, reported)
        gammaDotMin       1e-3;    // [1/s], for minStrainRate
        IMin              1e-6;    // mu is evaluated at max(I, IMin): a law need not hold
                                   // (log-linear: stay positive) down to I = 0
        <Law>Coeffs { ... }        // the law's coefficients
    \endverbatim

    The pressure field is not registered when the model is constructed (interFoam creates p
    after the mixture): until it is, the floor pMin is used. Written fields: I, muI,
    muIRegularised (1 where the regularisation is active) and muIWellposedness, C(I) of
    Barker et al. (2015), negative where the equations are well-posed.

SourceFiles
    muIViscosity.C
\*---------------------------------------------------------------------------*/

#ifndef muIViscosity_H
#define muIViscosity_H

#include "viscosityModel.H"
#include "dimensionedScalar.H"
#include "volFields.H"

namespace Foam
{
namespace viscosityModels
{

class muIViscosity
:
    public viscosityModel
{
public:

    enum class regularisationType { viscosityCap, minStrainRate, none };

private:

    // Private data

        dimensionedScalar d_;
        dimensionedScalar rhoP_;
        dimensionedScalar rho_;
        dimensionedScalar pMin_;
        word pName_;
        regularisationType regularisation_;
        dimensionedScalar nuMax_;
        dimensionedScalar gammaDotMin_;
        scalar IMin_;

        volScalarField nu_;
        volScalarField I_;
        volScalarField mu_;
        volScalarField regularised_;
        volScalarField wellposedness_;

    // Private Member Functions

        void readCommon(const dictionary& dict);

        //- Evaluate nu, I, mu, the regularisation flag and C on a set of values
        void evaluate
        (
            const scalarField& gammaDot,
            const scalarField& p,
            scalarField& nu,
            scalarField& I,
            scalarField& mu,
            scalarField& regularised,
            scalarField& C
        ) const;

        void calcNu();

protected:

    //- The law and its derivative, given by each derived class
    virtual scalar muOf(const scalar I) const = 0;
    virtual scalar dmuDIOf(const scalar I) const = 0;

    //- Call from the derived constructor, once the law's coefficients are read
    void initialise();

public:

    //- Runtime type information
    TypeName("muIViscosity");

    // Constructors

        muIViscosity
        (
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi
        );

    //- Destructor
    virtual ~muIViscosity() = default;

    // Member Functions

        virtual tmp<volScalarField> nu() const
        {
            return nu_;
        }

        virtual tmp<scalarField> nu(const label patchi) const
        {
            return nu_.boundaryField()[patchi];
        }

        virtual void correct()
        {
            calcNu();
        }

        virtual bool read(const dictionary& viscosityProperties);
};

} // End namespace viscosityModels
} // End namespace Foam

#endif
