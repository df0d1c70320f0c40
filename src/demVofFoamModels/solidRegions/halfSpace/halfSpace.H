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
    Foam::demVof::solidRegions::halfSpace

Description
    Solid where (x - point) . normal <= 0: normal is the outward normal of
    the solid.

Usage
    \verbatim
    slope
    {
        type    halfSpace;
        point   (0.127 0 0.5);
        normal  (-1 0 1);
    }
    \endverbatim

SourceFiles
    halfSpace.C

\*---------------------------------------------------------------------------*/

#ifndef demVof_solidRegions_halfSpace_H
#define demVof_solidRegions_halfSpace_H

#include "solidRegion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace solidRegions
{

/*---------------------------------------------------------------------------*\
                         Class halfSpace Declaration
\*---------------------------------------------------------------------------*/

class halfSpace
:
    public solidRegion
{
public:

    //- Runtime type information
    TypeName("halfSpace");


    // Constructors

        //- Construct from the region's dictionary
        explicit halfSpace(const dictionary& dict);


    //- Destructor
    virtual ~halfSpace() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidRegions
} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
