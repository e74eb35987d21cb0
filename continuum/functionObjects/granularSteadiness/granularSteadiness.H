/*---------------------------------------------------------------------------*\
    rheodrum: function objects for the continuum drum (OpenFOAM v1912)

Class
    Foam::functionObjects::granularSteadiness

Description
    Judges the steadiness of the granular phase: its kinetic energy and its centre of mass,
    recorded every time step, must stay within a relative tolerance over a trailing window
    (default: half a revolution). Prints them every write; says once when the flow became
    steady and, with stopWhenSteady, writes and ends the run there. Every step's values go to
    postProcessing/granularSteadiness/<startTime>/granularSteadiness.dat (time, kinetic
    energy [J/m], centre of mass x y [m], and the window's relative changes, -1 until full).

Usage
    \table
        Property       | Description                                        | Required | Default
        alpha          | the granular phase fraction field                  | no       | alpha.granular
        rho            | bulk density of the phase [kg/m3]                  | yes      |
        omega          | drum speed [rad/s]                                 | yes      |
        window         | trailing window [s]                                | no       | pi/omega
        tolerance      | relative change allowed over the window            | no       | 0.01
        lengthScale    | [m]: centre-of-mass changes are relative to it     | yes      |
        stopWhenSteady | write and end the run once steady                  | no       | false
    \endtable

    Example:
    \verbatim
    granularSteadiness
    {
        type            granularSteadiness;
        libs            ("libdrumFunctionObjects.so");
        alpha           alpha.granular;
        rho             1500;           // bulk density of the phase [kg/m3]
        omega           2.31;           // [rad/s]: window = pi/omega unless given
        window          1.36;           // [s], optional
        tolerance       0.01;           // relative change allowed over the window
        lengthScale     0.09;           // [m]: centre-of-mass changes are relative to it
        stopWhenSteady  false;
    }
    \endverbatim

SourceFiles
    granularSteadiness.C
\*---------------------------------------------------------------------------*/

#ifndef functionObjects_granularSteadiness_H
#define functionObjects_granularSteadiness_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "vector.H"

#include <deque>

namespace Foam
{
namespace functionObjects
{

class granularSteadiness
:
    public fvMeshFunctionObject,
    public writeFile
{
    struct sample { scalar t, energy; vector centre; };

    word alphaName_;
    scalar rho_, window_, tolerance_, lengthScale_;
    bool stopWhenSteady_;
    std::deque<sample> history_;
    scalar steadySince_;

    //- Relative change of the energy and the centre over the window (-1 until it is full)
    void change(scalar& energy, scalar& centre) const;

public:

    TypeName("granularSteadiness");

    granularSteadiness(const word& name, const Time& runTime, const dictionary& dict);

    virtual ~granularSteadiness() = default;

    virtual bool read(const dictionary& dict);
    virtual bool execute();
    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
