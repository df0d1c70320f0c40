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
    Foam::demVof::voidFractionModels::divided

Description
    The sphere of the particle cut into 29 parts of equal volume (a central
    ball and two shells of 14), each going to the cell its point falls in:
    particles that straddle cell faces share their volume between the
    cells.  For particles up to the size of the cells.  The volume moves
    between cells in lumps of 1/29 as a particle crosses a face, which
    shows as pressure noise through d(eps)/dt in dense, moving beds.

Usage
    In constant/couplingProperties:
    \verbatim
    voidFraction
    {
        type    divided;
    }
    \endverbatim

SourceFiles
    divided.C

\*---------------------------------------------------------------------------*/

#ifndef voidFractionModels_divided_H
#define voidFractionModels_divided_H

#include "voidFractionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace voidFractionModels
{

/*---------------------------------------------------------------------------*\
                           Class divided Declaration
\*---------------------------------------------------------------------------*/

class divided
:
    public voidFractionModel
{

public:

    //- Runtime type information
    TypeName("divided");


    // Constructors

        //- Construct from the voidFraction dictionary
        explicit divided(const dictionary& dict);


    //- Destructor
    virtual ~divided() = default;


    // Member Functions

        //- Radius over which a particle's volume is spread
        virtual scalar spreadRadius(const scalar r, const scalar Delta) const;

        //- Largest particle diameter in cell lengths
        virtual scalar maxDiameterRatio() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace voidFractionModels
} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
