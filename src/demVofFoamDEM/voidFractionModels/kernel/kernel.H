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
    Foam::demVof::voidFractionModels::kernel

Description
    The particle's volume spread smoothly over the cells whose centres lie
    within a sphere larger than the particle and than the cells,

        R = max(ratio r, cellRatio Delta),

    with weights V_c K(|x_c - x_p|/R), K(q) = (1 - q^2)^3, normalised over
    all ranks so that the whole volume is mapped.  The weights, and so the
    void fraction, change continuously as a particle moves: no jump of
    d(eps)/dt when it crosses a cell face (a sub-volume model moves volume
    in lumps, and continuity turns the lumps into pressure spikes).  It
    stays bounded when particles are as large as the cells or several
    times larger (a sphere of diameter 2 Delta alone would fill the cells
    it covers; spread over radius 2 r it peaks near 1/4 of that), and keeps
    the mean solid fraction of a packed bed, smoothing it over R.  The
    default.

    The ratio adapts to the particle's neighbours.  A packed particle (the
    other particles' solid fraction around it, sampled in a first pass
    over the loose radius, at least packedFraction) spreads over
    radiusRatio r, so that the edge of a dense pile stays sharp; a loose
    one (none around it) over looseRadiusRatio r, linearly in between.  A
    parcel of factor f samples the fluid and gives back its drag with the
    loose end f times wider (particleMap: its own wake).  With
    interiorRatio above 1 a packed particle inside a dense mass spreads
    over interiorRatio times its packed radius, one at the mass's edge
    over the packed radius: the
    edge is found from the first moment of the others' solid fraction s
    within twice the interior radius, m = |sum_c w_c s_c (x_c - x_p)| /
    (2 R_in sum_c w_c s_c), w_c = V_c K(|x_c - x_p|/(2 R_in)) (0 inside a
    uniform mass, about 0.25 at a plane edge), linearly from m = 0 to m =
    edgeMoment.  Inside a deep packed bed of parcels of 1.2 cells the
    pressure gradient is then Ergun's within 5 % (1.22 x with R = d:
    tests/test_dem_fluidisation.py); a bed of four parcels on a DEM floor
    the fluid passes through loses part of its bottom layer's drag (it
    held 0.93 of its weight), so it is not the default (docs/METHOD.md,
    Parcels).  A lone grain the size of a
    cell otherwise hinders itself: its own volume lowers eps_p in its
    cells (for a 1.2 cm grain on 1 cm cells below 0.8: Ergun's branch) and
    its own wake moves the fluid it samples, both as (d/2R)^3; with R = 3 d
    it falls within 1.1 % of its terminal velocity at d/Delta = 0.3-2
    (tests/test_single_grain_watts.py).  The routing to ranks uses the
    loose reach, the mapping two passes (docs/METHOD.md).  Cells with
    static solid receive the part of the particle's sphere they hold, not
    a kernel share (particleMap), so that a pile against a porosity slope
    has the geometric void fraction there.

    Reference (the kernel):
    \verbatim
        Wendland-type polynomial kernels as used in SPH; e.g.
        Monaghan, J.J. (2005).  Smoothed particle hydrodynamics.
        Rep. Prog. Phys. 68, 1703-1759.
    \endverbatim

Usage
    In constant/couplingProperties:
    \verbatim
    voidFraction
    {
        type            kernel;
        radiusRatio     2;      // packed: R >= radiusRatio r, >= 1
        looseRadiusRatio 6;     // loose: R >= looseRadiusRatio r (default
                                // max(6, radiusRatio); = radiusRatio: fixed)
        packedFraction  0.3;    // neighbours' solid fraction of a packed
                                // particle, in (0, 1]
        cellRatio       1;      // R >= cellRatio Delta_max, >= 1
        interiorRatio   1;      // packed R inside a dense mass over that
                                // at its edge, >= 1 (1: off)
        edgeMoment      0.2;    // the neighbours' first moment of an edge
                                // particle, in (0, 1]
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
namespace demVof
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

        //- Spread radius of a loose particle over its radius
        scalar looseRadiusRatio_;

        //- Neighbours' solid fraction of a packed particle
        scalar packedFraction_;

        //- Spread radius over cell length
        scalar cellRatio_;

        //- Packed spread inside a dense mass over that at its edge
        scalar interiorRatio_;

        //- Normalised first moment of the neighbours at a dense edge
        scalar edgeMoment_;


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

        //- The spread radius itself
        virtual scalar reach(const scalar r, const scalar Delta) const;

        //- looseRadiusRatio over radiusRatio
        virtual scalar looseRadiusFactor() const
        {
            return looseRadiusRatio_/radiusRatio_;
        }

        //- Neighbours' solid fraction of a packed particle
        virtual scalar packedFraction() const
        {
            return packedFraction_;
        }

        //- Packed spread inside a dense mass over that at its edge
        virtual scalar interiorRatio() const
        {
            return interiorRatio_;
        }

        //- Neighbours' normalised first moment of an edge particle
        virtual scalar edgeMoment() const
        {
            return edgeMoment_;
        }

        //- Yes: the kernel would spread volume into the static solid
        virtual bool splitsAtStaticSolid() const
        {
            return true;
        }

        //- Smooth kernel weights of the cells within the spread radius
        virtual void cellWeights
        (
            const cellLocator& locator,
            const point& x,
            const scalar R,
            const label centreCell,
            DynamicList<label>& cells,
            DynamicList<scalar>& weights
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace voidFractionModels
} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
