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
    Foam::demVof::solidRegions::convex

Description
    The intersection of several half-spaces (each solid where
    (x - point) . normal <= 0).

Usage
    \verbatim
    wedge
    {
        type    convex;
        planes
        (
            { point (0 0 0); normal (0 0 1); }
            { point (1 0 0); normal (1 0 0); }
        );
    }
    \endverbatim

SourceFiles
    convex.C

\*---------------------------------------------------------------------------*/

#ifndef demVof_solidRegions_convex_H
#define demVof_solidRegions_convex_H

#include "solidRegion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace solidRegions
{

/*---------------------------------------------------------------------------*\
                         Class convex Declaration
\*---------------------------------------------------------------------------*/

class convex
:
    public solidRegion
{
public:

    //- Runtime type information
    TypeName("convex");


    // Constructors

        //- Construct from the region's dictionary
        explicit convex(const dictionary& dict);


    //- Destructor
    virtual ~convex() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidRegions
} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
