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
    Foam::voidFractionModels::kernel

Description
    The particle's volume spread uniformly over a sphere larger than the
    particle and than the cell,

        R = max(radiusRatio r, cellRatio Delta),

    cut into nShells shells of nDirections equal parts around a central
    ball.  It stays bounded when particles are as large as the cells or up
    to several times larger (a sphere of diameter 2 Delta alone would fill
    the cells it covers; spread over radius 2 r it peaks at 1/8), and keeps
    the mean solid fraction of a packed bed, smoothing it over R.  Exactly
    volume-conserving like the other models.

Usage
    In constant/couplingProperties:
    \verbatim
    voidFraction
    {
        type        kernel;
        radiusRatio 2;      // R >= radiusRatio r, >= 1
        cellRatio   1;      // R >= cellRatio Delta, >= 0
        nShells     4;
        nDirections 32;
    }
    \endverbatim

SourceFiles
    kernel.C

\*---------------------------------------------------------------------------*/

#ifndef voidFractionModels_kernel_H
#define voidFractionModels_kernel_H

#include "voidFractionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace voidFractionModels
{

/*---------------------------------------------------------------------------*\
                           Class kernel Declaration
\*---------------------------------------------------------------------------*/

class kernel
:
    public voidFractionModel
{
    // Private Data

        //- Spread radius over particle radius
        scalar radiusRatio_;

        //- Spread radius over cell length
        scalar cellRatio_;


public:

    //- Runtime type information
    TypeName("kernel");


    // Constructors

        //- Construct from the voidFraction dictionary
        explicit kernel(const dictionary& dict);


    //- Destructor
    virtual ~kernel() = default;


    // Member Functions

        //- Radius over which a particle's volume is spread
        virtual scalar spreadRadius(const scalar r, const scalar Delta) const;

        //- Largest particle diameter in cell lengths
        virtual scalar maxDiameterRatio() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace voidFractionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
