/*---------------------------------------------------------------------------*\
    rheodrum: mu(I) viscosity models for OpenFOAM v1912 — the run-time selectable instances
    of muILaw (muIModels.H), as OpenFOAM's make*.C files make theirs
\*---------------------------------------------------------------------------*/

#include "muIModels.H"
#include "addToRunTimeSelectionTable.H"

// The model's name is the law's (MuILaws.hpp).
#define makeMuILaw(Model)                                                      \
    defineTemplateTypeNameAndDebugWithName                                     \
    (                                                                          \
        Model, ::Foam::viscosityModels::Model::lawType::name(), 0              \
    );                                                                         \
    addToRunTimeSelectionTable(viscosityModel, Model, dictionary)

namespace Foam
{
namespace viscosityModels
{
    makeMuILaw(JopMuI);
    makeMuILaw(daCruzMuI);
    makeMuILaw(logLinearMuI);
    makeMuILaw(BarkerGrayMuI);
}
}
