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
    Foam::demVof::solidRegions::surface

Description
    The inside of a closed, consistently oriented triangulated surface
    (STL, OBJ...), from the signed vertical columns below its triangles.

Usage
    \verbatim
    pile
    {
        type    surface;
        file    "constant/triSurface/pile.stl";
    }
    \endverbatim

SourceFiles
    surface.C

\*---------------------------------------------------------------------------*/

#ifndef demVof_solidRegions_surface_H
#define demVof_solidRegions_surface_H

#include "solidRegion.H"
#include "triSurface.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace solidRegions
{

/*---------------------------------------------------------------------------*\
                         Class surface Declaration
\*---------------------------------------------------------------------------*/

class surface
:
    public solidRegion
{
    // Private Data

        //- The surface file
        fileName file_;


    // Private Member Functions

        //- Stop if the surface is not closed or not consistently oriented
        void checkSurface(const triSurface& surf) const;


public:

    //- Runtime type information
    TypeName("surface");


    // Constructors

        //- Construct from the region's dictionary
        explicit surface(const dictionary& dict);


    //- Destructor
    virtual ~surface() = default;


    // Member Functions

        //- Add the region's solid fraction to every cell
        virtual void add
        (
            const fvMesh& mesh,
            const List<boundBox>& cellBoxes,
            scalarField& so
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidRegions
} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
