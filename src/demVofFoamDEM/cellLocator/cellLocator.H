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
    Foam::demVof::cellLocator

Description
    Finds the cell of this rank's mesh that holds a point in constant time:
    the cells' bounding boxes are binned once in a uniform grid of about
    one cell per bin, a query tests only the cells of its bin (a box test
    first, the exact point-in-cell test only for cells that are not
    axis-aligned boxes).  A seed cell, e.g. the cell of the particle at the
    last coupling, is tried first.  The cells near a point (cellsNear, for
    the kernels) come from a second binning of the cell centres, each cell
    in one bin, over the bins the sphere meets.

SourceFiles
    cellLocator.C

\*---------------------------------------------------------------------------*/

#ifndef cellLocator_H
#define cellLocator_H

#include "polyMesh.H"
#include "boundBox.H"
#include "CompactListList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{

/*---------------------------------------------------------------------------*\
                         Class cellLocator Declaration
\*---------------------------------------------------------------------------*/

class cellLocator
{
    // Private Data

        //- The mesh
        const polyMesh& mesh_;

        //- Bounding box of every cell
        List<boundBox> cellBb_;

        //- Is the cell its own bounding box (axis-aligned hexahedron)?
        boolList isBox_;

        //- Bins over the local mesh bounding box
        boundBox bb_;
        Vector<label> nBins_;
        vector binSize_;

        //- Cells whose bounding box meets each bin
        CompactListList<label> binCells_;

        //- Cells whose centre is in each bin (each cell in one bin)
        CompactListList<label> centreBinCells_;


    // Private Member Functions

        //- Bins of about one cell each over the mesh's bounding box
        void sizeBins();

        //- The bins a cell's bounding box meets
        labelList binsOf(const boundBox& cbb) const;

        //- List the cells of every bin
        void fillBins();

        //- Bin index of a point, -1 outside
        label bin(const point& p) const;

        //- Is p in cell celli?
        bool inCell(const point& p, const label celli) const;


public:

    // Constructors

        //- Construct for this rank's mesh
        explicit cellLocator(const polyMesh& mesh);


    // Member Functions

        //- The cell holding p, or -1 if p is not in this rank's mesh
        label findCell(const point& p, const label seed = -1) const;

        //- Cells of this rank whose centre is within distance R of p
        void cellsNear
        (
            const point& p,
            const scalar R,
            DynamicList<label>& cells
        ) const;

        //- Bounding box of a cell
        const boundBox& cellBox(const label celli) const
        {
            return cellBb_[celli];
        }

        //- Is the cell an axis-aligned box?
        bool isBox(const label celli) const
        {
            return isBox_[celli];
        }

        //- The mesh
        const polyMesh& mesh() const
        {
            return mesh_;
        }

        //- Bounding box of this rank's mesh
        const boundBox& bounds() const
        {
            return bb_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
