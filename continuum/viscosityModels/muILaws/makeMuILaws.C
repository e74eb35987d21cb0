/*---------------------------------------------------------------------------*\
    rheodrum: mu(I) viscosity models for OpenFOAM v1912 — the run-time selectable instances
    of muILaw (muILaws.H), as OpenFOAM's make*.C files make theirs
\*---------------------------------------------------------------------------*/

#include "muILaws.H"
#include "addToRunTimeSelectionTable.H"

#define makeMuILaw(Law)                                                        \
    defineTemplateTypeNameAndDebugWithName(Law, #Law, 0);                      \
    addToRunTimeSelectionTable(viscosityModel, Law, dictionary)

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
