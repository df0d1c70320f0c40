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


\*---------------------------------------------------------------------------*/

#include "cellBoxes.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::List<Foam::boundBox> Foam::demVof::cellBoxes(const polyMesh& mesh)
{
    List<boundBox> bbs(mesh.nCells());
    forAll(bbs, celli)
    {
        bbs[celli] = boundBox
        (
            mesh.cells()[celli].points(mesh.faces(), mesh.points()),
            false
        );
    }
    return bbs;
}


// ************************************************************************* //
