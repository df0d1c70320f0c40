/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | demVofFoam: DEM-VOF solid-liquid-gas flows
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912 and LIGGGHTS 3.8
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of demVofFoam, distributed under the terms of the
    GNU General Public License version 3 or later, as OpenFOAM is.

Class
    Foam::functionObjects::liquidMotion

Group
    grpFieldFunctionObjects

Description
    How strongly the liquid moves: written every time it runs,

      - Umax: the largest velocity magnitude in the cells full of liquid
        (alpha >= fullLiquid, default 0.99): the interface cells, where
        VOF's spurious velocities of the light phase live, are left out;
      - kineticEnergy: 1/2 rho_l sum(eps alpha |U|^2 V) [J];
      - circulation: sum(eps alpha |omega . n| V)/W [m^2/s], the vorticity
        about the axis n (default the width direction y) integrated over
        the liquid of the section, per unit width W (the mesh extent along
        n).  The net vorticity of a closed liquid body is nearly zero, its
        magnitude measures the circulation that a slide drives.

    Output: postProcessing/<name>/<startTime>/liquidMotion.dat

Usage
    \verbatim
    motion
    {
        type            liquidMotion;
        libs            ("libdemVofFoamFunctionObjects.so");
        alpha           alpha.water;        // default alpha.water
        axis            (0 1 0);            // default (0 1 0)
        rho             1000;               // liquid density, required
        fullLiquid      0.99;               // default 0.99, in (0, 1]
        writeControl    timeStep;
        writeInterval   1;
    }
    \endverbatim

SourceFiles
    liquidMotion.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_liquidMotion_H
#define functionObjects_liquidMotion_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                         Class liquidMotion Declaration
\*---------------------------------------------------------------------------*/

class liquidMotion
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private Data

        //- Name of the liquid fraction field
        word alphaName_;

        //- Axis of the circulation
        vector axis_;

        //- Liquid density
        scalar rho_;

        //- Mesh extent along the axis
        scalar width_;

        //- Least alpha of the cells that Umax looks at
        scalar fullLiquid_;


    // Private Member Functions

        //- Header of the output file
        void writeFileHeader(Ostream& os);


public:

    //- Runtime type information
    TypeName("liquidMotion");


    // Constructors

        //- Construct from Time and dictionary
        liquidMotion
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~liquidMotion() = default;


    // Member Functions

        //- Read the settings
        virtual bool read(const dictionary& dict);

        //- Nothing to do between writes
        virtual bool execute();

        //- Compute and write
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
