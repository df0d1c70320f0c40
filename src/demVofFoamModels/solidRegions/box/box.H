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
    Foam::demVof::solidRegions::box

Description
    An axis-aligned box.

Usage
    \verbatim
    block
    {
        type    box;
        min     (1 0 0);
        max     (1.2 0.1 0.1);
    }
    \endverbatim

SourceFiles
    box.C

\*---------------------------------------------------------------------------*/

#ifndef demVof_solidRegions_box_H
#define demVof_solidRegions_box_H

#include "solidRegion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace solidRegions
{

/*---------------------------------------------------------------------------*\
                         Class box Declaration
\*---------------------------------------------------------------------------*/

class box
:
    public solidRegion
{
public:

    //- Runtime type information
    TypeName("box");


    // Constructors

        //- Construct from the region's dictionary
        explicit box(const dictionary& dict);


    //- Destructor
    virtual ~box() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidRegions
} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
