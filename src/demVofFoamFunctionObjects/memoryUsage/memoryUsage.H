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
    Foam::functionObjects::memoryUsage

Group
    grpUtilitiesFunctionObjects

Description
    The memory the run holds: the resident memory now and its peak so far
    (VmRSS, VmHWM of /proc/self/status) of the largest rank [MB], written
    every time it runs.

    Output: postProcessing/<name>/<startTime>/memoryUsage.dat

Usage
    \verbatim
    memory
    {
        type            memoryUsage;
        libs            ("libdemVofFoamFunctionObjects.so");
        writeControl    writeTime;
    }
    \endverbatim

SourceFiles
    memoryUsage.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_memoryUsage_H
#define functionObjects_memoryUsage_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                         Class memoryUsage Declaration
\*---------------------------------------------------------------------------*/

class memoryUsage
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private Member Functions

        //- Header of the output file
        void writeFileHeader(Ostream& os);


public:

    //- Runtime type information
    TypeName("memoryUsage");


    // Constructors

        //- Construct from Time and dictionary
        memoryUsage
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~memoryUsage() = default;


    // Member Functions

        //- Read the settings
        virtual bool read(const dictionary& dict);

        //- Nothing to do between writes
        virtual bool execute();

        //- Measure and write
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
