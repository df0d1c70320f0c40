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
    Foam::demVof::solidRegion

Description
    A region of static solid for setSolidFraction, selected by its type
    as setFields selects topoSetSources: it adds its solid fraction V_o/V
    to every cell, exactly (cells cut into OpenFOAM's tetrahedra, clipped
    by the planes bounding the solid).

SourceFiles
    solidRegion.C
    solidRegionNew.C

\*---------------------------------------------------------------------------*/

#ifndef demVof_solidRegion_H
#define demVof_solidRegion_H

#include "fvMesh.H"
#include "volMesh.H"
#include "boundBox.H"
#include "convexPolyhedron.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{

/*---------------------------------------------------------------------------*\
                         Class solidRegion Declaration
\*---------------------------------------------------------------------------*/

class solidRegion
{
protected:

    // Protected Data

        //- The region's dictionary (for messages)
        const dictionary& dict_;

        //- A convex region: the intersection of half-spaces (set by the
        //  derived class; not used by those that override add)
        List<convexPolyhedron::halfSpace> region_;


    // Protected Member Functions

        //- A half-space from 'point' and 'normal' (the solid's outward
        //  normal): solid where (x - point) . normal <= 0
        static convexPolyhedron::halfSpace readHalfSpace
        (
            const dictionary& dict
        );

        //- Add sign times the fraction of each cell inside the convex
        //  region (the intersection of the half-spaces)
        static void addConvex
        (
            const fvMesh& mesh,
            const List<boundBox>& cellBoxes,
            const UList<convexPolyhedron::halfSpace>& region,
            const scalar sign,
            scalarField& so
        );


public:

    //- Runtime type information
    TypeName("solidRegion");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            solidRegion,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the region's dictionary
        explicit solidRegion(const dictionary& dict);

        //- No copy construct
        solidRegion(const solidRegion&) = delete;

        //- No copy assignment
        void operator=(const solidRegion&) = delete;


    // Selectors

        //- Select by the dictionary's 'type'
        static autoPtr<solidRegion> New(const dictionary& dict);


    //- Destructor
    virtual ~solidRegion() = default;


    // Member Functions

        //- Add the region's solid fraction to every cell (of the convex
        //  region_, unless overridden)
        virtual void add
        (
            const fvMesh& mesh,
            const List<boundBox>& cellBoxes,
            scalarField& so
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
