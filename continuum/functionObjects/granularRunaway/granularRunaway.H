/*---------------------------------------------------------------------------*\
    rheodrum: function objects for the continuum drum (OpenFOAM v1912)

Class
    Foam::functionObjects::granularRunaway

Description
    Stops a diverging run at once, with a diagnosis. Every time step it checks that the fields
    are finite (U, p_rgh, the granular phase fraction), that no granular cell (alpha at least
    alphaBed) moves faster than speedLimit times the wall speed omega R, and that the time step
    has not collapsed below deltaTCollapse times the median of the run's own earlier steps. On
    the first failure it names the time, the step, the check, the field, the cell and its
    position, and the last good write; a time directory written at the failing step itself is
    renamed to <time>.diverged (its fields are the runaway's, not a result); then it ends the
    run with a fatal error (non-zero exit; under MPI every rank stops). Earlier writes are kept.

Usage
    \table
        Property       | Description                                          | Required | Default
        alpha          | the granular phase fraction field                    | no       | alpha.granular
        omega          | drum speed [rad/s]                                   | yes      |
        radius         | drum radius [m] (wall speed omega radius)            | yes      |
        alphaBed       | cells with alpha at least this are granular          | no       | 0.5
        speedLimit     | largest granular speed / wall speed                  | no       | 10
        deltaTCollapse | smallest time step / median of the earlier steps     | no       | 0.01
        minSteps       | earlier steps before the time step is judged         | no       | 50
    \endtable

    Example:
    \verbatim
    granularRunaway
    {
        type            granularRunaway;
        libs            ("libdrumFunctionObjects.so");
        omega           2.31;           // [rad/s]
        radius          0.09;           // [m]
        speedLimit      10;             // the quick drum's fastest granular cell is 2-3 wall speeds
        deltaTCollapse  0.01;
    }
    \endverbatim

SourceFiles
    granularRunaway.C
\*---------------------------------------------------------------------------*/

#ifndef functionObjects_granularRunaway_H
#define functionObjects_granularRunaway_H

#include "fvMeshFunctionObject.H"
#include "volFields.H"

#include <vector>

namespace Foam
{
namespace functionObjects
{

class granularRunaway
:
    public fvMeshFunctionObject
{
    word alphaName_;
    scalar wallSpeed_, alphaBed_, speedLimit_, deltaTCollapse_;
    label minSteps_;
    std::vector<scalar> deltaTs_;
    word lastWrite_;

    //- The first cell (of this rank) where a field is not finite, or -1
    template<class Type>
    static label nonFinite(const GeometricField<Type, fvPatchField, volMesh>& f);

    //- Report the failure and end the run (never returns)
    void diverged(const string& check, const word& field, label cell, const string& value);

public:

    TypeName("granularRunaway");

    granularRunaway(const word& name, const Time& runTime, const dictionary& dict);

    virtual ~granularRunaway() = default;

    virtual bool read(const dictionary& dict);
    virtual bool execute();
    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
