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
    Foam::demVof::voidFractionModels::centre

Description
    All of a particle's volume in the cell that holds its centre.  For
    particles much smaller than the cells; a particle larger than its cell
    would fill it more than full.

Usage
    In constant/couplingProperties:
    \verbatim
    voidFraction
    {
        type    centre;
    }
    \endverbatim

SourceFiles
    centre.C

\*---------------------------------------------------------------------------*/

#ifndef voidFractionModels_centre_H
#define voidFractionModels_centre_H

#include "voidFractionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace voidFractionModels
{

/*---------------------------------------------------------------------------*\
                           Class centre Declaration
\*---------------------------------------------------------------------------*/

class centre
:
    public voidFractionModel
{

public:

    //- Runtime type information
    TypeName("centre");


    // Constructors

        //- Construct from the voidFraction dictionary
        explicit centre(const dictionary& dict);


    //- Destructor
    virtual ~centre() = default;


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
