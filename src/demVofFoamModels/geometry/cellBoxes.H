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

Description
    The bounding box of every cell of a mesh.

SourceFiles
    cellBoxes.C

\*---------------------------------------------------------------------------*/

#ifndef demVofCellBoxes_H
#define demVofCellBoxes_H

#include "polyMesh.H"
#include "boundBox.H"

namespace Foam
{
namespace demVof
{

//- The bounding box of each cell of the mesh
List<boundBox> cellBoxes(const polyMesh& mesh);

} // End namespace demVof
} // End namespace Foam

#endif

// ************************************************************************* //
