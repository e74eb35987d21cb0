/*---------------------------------------------------------------------------*\
    rheodrum: mu(I) viscosity models for OpenFOAM v1912

Class
    Foam::viscosityModels::muIViscosity

Description
    Base of the mu(I) viscosity models (Jop et al. 2006): eta = mu(I) p / |gammaDot|,
    I = |gammaDot| d sqrt(rhoP/p), nu = eta/rho with rho the phase's (bulk) density and
    rhoP the particle density. |gammaDot| = strainRate() = sqrt(2)|D|. The law mu(I) is the
    derived class's, from continuum/muI/MuILaws.hpp.

Usage
    Entries of the phase's dictionary (constant/transportProperties):
    \table
        Property           | Description                                      | Required | Default
        transportModel     | JopMuI, daCruzMuI, logLinearMuI or BarkerGrayMuI | yes      |
        particleDiameter   | d [m]                                            | yes      |
        particleDensity    | rhoP [kg/m3]                                     | yes      |
        rho                | bulk density phi rhoP [kg/m3] (the mixture reads it too) | yes |
        pMin               | pressure floor [Pa]                              | yes      |
        nuMax              | the cap [m2/s] (with none, the unavoidable cap)  | yes      |
        p                  | name of the pressure field (total pressure)      | no       | p
        pressure           | total: p as it is; granular: p - rhoAmbient gh   | no       | total
        rhoAmbient         | ambient density [kg/m3], for pressure granular   | for granular | 0
        interfaceViscosity | mixture: alpha-weighted; granular: cells with alpha >= alphaSmall carry the whole granular viscosity | no | mixture
        alphaSmall         | for interfaceViscosity granular, in (0, 1]       | no       | 0.1
        alpha              | name of the phase fraction field                 | no       | alpha.<phase>
        regularisation     | viscosityCap, minStrainRate or none              | no       | viscosityCap
        gammaDotMin        | [1/s], for minStrainRate                         | for minStrainRate | 0
        IMin               | mu is evaluated at max(I, IMin)                  | no       | 1e-6
        viscosityStencil   | cell: nu from the cell strain rate (the solver interpolates it); face: also nuf.<phase> from each face's strain rate (granularInterFoam's stress then uses it) | no | cell
        \<Law\>Coeffs     | the law's coefficients (muIModels.H)               | yes      |
    \endtable

    Example:
    \verbatim
    granular
    {
        transportModel     JopMuI;
        particleDiameter   0.003;
        particleDensity    2500;
        rho                1500;
        pMin               1;
        nuMax              100;
        pressure           granular;
        rhoAmbient         1.2;
        regularisation     viscosityCap;
        JopMuICoeffs { mu1 0.38186; mu2 0.64346; I0 0.279; }
    }
    \endverbatim

    The pressure field is not registered when the model is constructed (interFoam creates p
    after the mixture): until it is, the floor pMin is used. gh = g.(x - hRef) is the
    solver's field: with hRef at the pressure reference point (where the ambient pressure is
    pRefValue = 0), pressure granular is zero in the ambient at rest. The phase fraction is
    alpha.<phase>, the phase being the name of this dictionary. Written fields: I, muI,
    muIRegularised (1 where the regularisation is active) and muIWellposedness, C(I) of
    Barker et al. (2015), negative where the equations are well-posed.

    viscosityStencil face: the viscosity perturbation of a cell-centred viscosity reaches the
    momentum through the cell gradient and an interpolation, whose symbol sin(k h)/h falls short
    of the compact Laplacian's 2 sin(k h/2)/h; where the law is ill-posed its growth, a few per
    cent of the two, is then lost for waves shorter than some 20 cells
    (continuum/verification/shear-growth, docs/stability.md). At faces the strain rate takes the
    compact normal derivative, snGrad(U), and interpolates the tangential ones; the face
    viscosity is registered as nuf.<phase> (not written).

SourceFiles
    muIViscosity.C
\*---------------------------------------------------------------------------*/

#ifndef muIViscosity_H
#define muIViscosity_H

#include "viscosityModel.H"
#include "dimensionedScalar.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "Enum.H"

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
    enum class pressureType { total, granular };
    enum class interfaceType { mixture, granular };
    enum class stencilType { cell, face };

    static const Enum<regularisationType> regularisationTypeNames;
    static const Enum<pressureType> pressureTypeNames;
    static const Enum<interfaceType> interfaceTypeNames;
    static const Enum<stencilType> stencilTypeNames;

protected:

    // Protected data

        dimensionedScalar d_;
        dimensionedScalar rhoP_;
        dimensionedScalar rho_;
        dimensionedScalar pMin_;
        word pName_;
        pressureType pressure_;
        dimensionedScalar rhoAmbient_;
        interfaceType interface_;
        scalar alphaSmall_;
        word alphaName_;
        regularisationType regularisation_;
        dimensionedScalar nuMax_;
        dimensionedScalar gammaDotMin_;
        scalar IMin_;
        stencilType stencil_;

        volScalarField nu_;
        volScalarField I_;
        volScalarField mu_;
        volScalarField regularised_;
        volScalarField wellposedness_;

        //- The viscosity from the face strain rates, for viscosityStencil face
        autoPtr<surfaceScalarField> nuf_;

    // Protected Member Functions

        //- A field the model computes and writes with the solution
        static IOobject writtenField(const word& name, const volVectorField& U);

        //- The pressure of I (pressure total or granular), not yet floored; pMin until p exists
        tmp<volScalarField> granularPressure() const;

        //- The phase fraction, 1 until it exists
        tmp<volScalarField> phaseFraction() const;

        //- The mixture's share of a granular viscosity: capped at nuMax (capped set then),
        //  and for interfaceViscosity granular divided by max(alpha, alphaSmall)
        scalar phaseViscosity(const scalar nuGranular, const scalar alpha, bool& capped) const;

        //- Evaluate nu and the written fields from the velocity and the pressure
        virtual void calcNu();

        //- The viscosity at a Coulomb wall's faces capped by its friction (coulombWallVelocity)
        void limitAtCoulombWall(const label patchi, scalarField& nu, const scalarField& p, const scalarField& alpha) const;

        //- nuf from the face strain rates, for viscosityStencil face
        void calcFaceNu(const volTensorField& gradU, const volScalarField& p, const volScalarField& alpha);

private:

    // Private Member Functions

        void readCommon(const dictionary& dict);

        //- nu on a set of values, its diagnostics into scratch
        void evaluateNu
        (
            const scalarField& gammaDot,
            const scalarField& p,
            const scalarField& alpha,
            scalarField& nu
        ) const;

        //- Evaluate nu, I, mu, the regularisation flag and C on a set of values
        void evaluate
        (
            const scalarField& gammaDot,
            const scalarField& p,
            const scalarField& alpha,
            scalarField& nu,
            scalarField& I,
            scalarField& mu,
            scalarField& regularised,
            scalarField& C
        ) const;

protected:

    //- The law and its derivative, given by each derived class
    virtual scalar muOf(const scalar I) const = 0;
    virtual scalar dmuDIOf(const scalar I) const = 0;

    //- C(I) of Barker et al. (2015) for the law of muOf and dmuDIOf
    scalar wellposednessOf(const scalar I) const;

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
