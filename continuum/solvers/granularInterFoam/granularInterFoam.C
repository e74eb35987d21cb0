/*---------------------------------------------------------------------------*\
    rheodrum: granularInterFoam, interFoam v1912 with the consistent pressure correction

Application
    granularInterFoam

Description
    interFoam (two incompressible, isothermal immiscible fluids, VoF) for a phase far more
    viscous than rho dx^2/dt, such as a mu(I) bed under air. It is interFoam v1912 (this file
    is its interFoam.C; every other include but pEqn.H is interFoam's own) with the consistent
    (PISO-C, as pimpleFoam's) pressure correction: interFoam corrects the velocity by
    (1/A) grad(p_rgh), and in such a bed 1/A ~ dx^2/nu moves a cell without its neighbours, so
    that the pressure correctors sweep the viscous coupling like Jacobi iterations and leave the
    bed's pressure level, and with it a pressure-dependent viscosity, swinging from step to step
    unless dt is limited by the viscosity. 1/(A - H1) ~ dt/rho moves the bed together; the
    time step is then the Courant number's (docs/continuum.md).

    Entry in system/fvSolution, PIMPLE dictionary:
    \verbatim
        consistent  yes;    // no: interFoam's correction
        ddtCorr     yes;    // no: drop the flux's time-derivative (Rhie-Chow) correction
    \endverbatim
    The ddtCorr term keeps a face flux's departure from the interpolated velocity from one step
    to the next (its coupling coefficient depends on the local flux); without it that departure
    is O(dt) and the grid's continuity is that of the interpolated cell velocities, as the
    semi-discrete growth rates of muI::collocated_growth_rate assume
    (continuum/verification/shear-growth).

    Copyright (C) 2011-2017 OpenFOAM Foundation (interFoam), GPL v3 or later.
\*---------------------------------------------------------------------------*/
#include "fvCFD.H"
#include "dynamicFvMesh.H"
#include "CMULES.H"
#include "EulerDdtScheme.H"
#include "localEulerDdtScheme.H"
#include "CrankNicolsonDdtScheme.H"
#include "subCycle.H"
#include "immiscibleIncompressibleTwoPhaseMixture.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "CorrectPhi.H"
#include "fvcSmooth.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "interFoam with the consistent (PISO-C) pressure correction:"
        " two incompressible, isothermal immiscible fluids"
        " using VOF phase-fraction based interface capturing.\n"
        "With optional mesh motion and mesh topology changes including"
        " adaptive re-meshing."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createDynamicFvMesh.H"
    #include "initContinuityErrs.H"
    #include "createDyMControls.H"
    #include "createFields.H"
    #include "createAlphaFluxes.H"
    #include "initCorrectPhi.H"
    #include "createUfIfPresent.H"

    turbulence->validate();

    if (!LTS)
    {
        #include "CourantNo.H"
        #include "setInitialDeltaT.H"
    }

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //
    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readDyMControls.H"
        const bool ddtCorr = pimple.dict().lookupOrDefault<bool>("ddtCorr", true);

        if (LTS)
        {
            #include "setRDeltaT.H"
        }
        else
        {
            #include "CourantNo.H"
            #include "alphaCourantNo.H"
            #include "setDeltaT.H"
        }

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        // --- Pressure-velocity PIMPLE corrector loop
        while (pimple.loop())
        {
            if (pimple.firstIter() || moveMeshOuterCorrectors)
            {
                mesh.update();

                if (mesh.changing())
                {
                    // Do not apply previous time-step mesh compression flux
                    // if the mesh topology changed
                    if (mesh.topoChanging())
                    {
                        talphaPhi1Corr0.clear();
                    }

                    gh = (g & mesh.C()) - ghRef;
                    ghf = (g & mesh.Cf()) - ghRef;

                    MRF.update();

                    if (correctPhi)
                    {
                        // Calculate absolute flux
                        // from the mapped surface velocity
                        phi = mesh.Sf() & Uf();

                        #include "correctPhi.H"

                        // Make the flux relative to the mesh motion
                        fvc::makeRelative(phi, U);

                        mixture.correct();
                    }

                    if (checkMeshCourantNo)
                    {
                        #include "meshCourantNo.H"
                    }
                }
            }

            #include "alphaControls.H"
            #include "alphaEqnSubCycle.H"

            mixture.correct();

            if (pimple.frozenFlow())
            {
                continue;
            }

            #include "UEqn.H"

            // --- Pressure corrector loop
            while (pimple.correct())
            {
                #include "pEqn.H"
            }

            if (pimple.turbCorr())
            {
                turbulence->correct();
            }
        }

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
