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
    Foam::demVof::particleMap

Description
    Where the particles of this rank (as LIGGGHTS decomposes them) lie in
    the fluid mesh (as OpenFOAM decomposes it), and the weights of their
    cells.

    update() sends each particle to the ranks whose part of the mesh its
    weights can reach, with its periodic images (a sparse exchange, no
    all-to-all gather); there the void fraction model gives the weights of
    its cells, which are normalised over all ranks.  A particle whose
    centre no rank holds is outside the mesh: found() is 0 for it and it
    gets no cells.  A rank holds the particles it receives in the order of
    their tags, so that the sums over particles into its cells do not
    depend on LIGGGHTS' decomposition (a restart repeats the continued run
    bit for bit in parallel too, when LIGGGHTS' balance moves a grain to
    another rank).

    With static solid in the mesh and a smooth model (the kernel), cells
    with static solid receive the part of the particle's own sphere they
    hold and the model spreads the rest over the cells without
    (particleMapStatic.C, docs/METHOD.md).

    A particle has two sets of weights: its volume's, and those of its
    sample of the fluid and of its drag's reaction.  They are one set for
    grains; a parcel (spreadScale above 1) samples with the loose end
    spreadScale times wider.  The pair average() / spread(amounts, true)
    carries values between cells and particles with the sample's weights:
    the weighted average of a cell field over each particle's cells
    (summed over the ranks), and a per-particle amount spread over its
    cells per unit cell volume.  A particle's amount spread over the mesh
    is therefore exactly what the particle has: what the fluid receives,
    the particles lose.  spread(amounts) spreads with the volume's
    weights (the particle solid fraction).

SourceFiles
    particleMap.C
    particleMapRoute.C
    particleMapLocate.C
    particleMapRadius.C
    particleMapStatic.C
    particleMapTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef particleMap_H
#define particleMap_H

#include "fvMesh.H"
#include "volMesh.H"
#include "cellLocator.H"
#include "voidFractionModel.H"
#include "mapDistribute.H"
#include "Map.H"
#include "vector2D.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{

/*---------------------------------------------------------------------------*\
                         Class particleMap Declaration
\*---------------------------------------------------------------------------*/

class particleMap
{
    // Private Data

        //- The fluid mesh
        const fvMesh& mesh_;

        //- The void fraction model: reach and weights of a particle
        const voidFractionModel& model_;

        //- Where its settings are, for messages
        const fileName dictName_;

        //- What to say of the particles' size if they are too large
        //  (parcels: their coarse-graining factors)
        string sizeHint_;

        //- Point location on this rank
        cellLocator locator_;

        //- Every rank's mesh bounding box
        List<boundBox> procBb_;

        //- Bounding box of the whole mesh
        boundBox meshBb_;

        //- Largest cell length (global), for the spread radius
        scalar DeltaMax_;

        //- Periodic images: the zero shift first, then the shifts of the
        //  translational cyclic patches and their combinations
        List<vector> images_;

        //- Routing: this rank's particles to the ranks that map them
        autoPtr<mapDistribute> map_;

        //- Number of this rank's particles
        label nLocal_;

        //- Number of particles mapped here (from any rank)
        label nRemote_;

        //- Static solid fraction of this rank's cells (empty: none in any
        //  rank's mesh, or a model that does not split at it)
        scalarField staticFraction_;

        //- Largest half-diagonal of a cell with static solid, and of any
        //  cell (global)
        scalar staticReach_;
        scalar cellReach_;

        //- Sampling points of the unit ball, equal volumes
        pointField ballPoints_;

        //- Cells on this rank and normalised weights of each mapped
        //  particle
        labelListList rCells_;
        List<scalarList> rWeights_;

        //- Cells on this rank and normalised weights of each mapped
        //  particle's sample of the fluid, where it differs from its
        //  spread (sampleApart_: parcels, whose loose sample is wider)
        labelListList sCells_;
        List<scalarList> sWeights_;
        bool sampleApart_;

        //- Per mapped particle: its centre and diameter, as located
        //  (for its own share and the neighbours' moment)
        pointField rX_;
        scalarField rD_;

        //- Until normalised: the numbers of spread weights and of the
        //  static split's (then the free cells' shares of the sphere)
        List<labelPair> nParts_;

        //- Cell of each particle's centre at the last update, by tag
        Map<label> lastCell_;

        //- Fraction of each particle's volume found in the mesh (0: its
        //  centre is in no rank's mesh)
        scalarField found_;

        //- Time in communication between the ranks so far
        mutable scalar exchangeTime_;

        //- Work space of weigh()
        mutable DynamicList<label> scratchCells_;
        mutable DynamicList<scalar> scratchWeights_;
        mutable DynamicList<label> staticCells_;
        mutable DynamicList<scalar> staticWeights_;
        mutable DynamicList<label> freeCells_;
        mutable DynamicList<scalar> freeWeights_;
        mutable DynamicList<label> nearCells_;

        //- Per cell: its place in the list being merged into, or -1
        //  (merge)
        mutable labelList slot_;


    // Private Member Functions

        //- The shifts of the mesh's translational cyclic patches (the same
        //  on every rank)
        List<vector> cyclicShifts() const;

        //- The periodic images: every combination of the shifts
        void findImages();

        //- Does the ball (x, R) meet the box?
        static bool meets(const boundBox& bb, const point& x, const scalar R);

        //- This rank's particles that each rank maps (their reach meets
        //  its part of the mesh, with the periodic images)
        labelListList destinations
        (
            const pointField& x,
            const scalarField& d
        ) const;

        //- The received particles (tags rtag) put in the order of their
        //  tags: constructMap's slots renumbered; the order returned
        static labelList sortByTag
        (
            const labelList& rtag,
            labelListList& constructMap
        );

        //- Route the particles to the ranks that map them; there they
        //  are in the order of their tags, which it returns
        labelList route
        (
            const labelList& tag,
            const pointField& x,
            const scalarField& d
        );

        //- The cells and raw weights of a particle of diameter d, spread
        //  as one of diameter dMap, and its periodic images on this rank:
        //  the spread, then the sphere's shares of cells with static solid
        //  (nParts: their numbers; staticSums: the sphere's share of
        //  static cells, the spread's weights removed from them); the sum
        //  of the spread weights and whether its centre (or an image's) is
        //  in this rank's mesh
        vector weigh
        (
            const point& x,
            const scalar d,
            const scalar dMap,
            const label centreCell,
            DynamicList<label>& cells,
            DynamicList<scalar>& weights,
            labelPair& nParts,
            vector& staticSums
        ) const;

        // Static solid (particleMapStatic.C)

            //- Read the static solid fraction, if the model splits at it,
            //  and set the sampling points
            void setStatic();

            //- Does the sphere (x, r) meet a cell of this rank with static
            //  solid?
            bool nearStatic(const point& x, const scalar r) const;

            //- Add the shares of the sphere (x, r) in this rank's cells
            //  of nearCells_ with static solid (ofStatic: to staticCells_)
            //  or without (to freeCells_): exact in box cells, else
            //  sampled; their sum
            scalar addShares
            (
                const point& x,
                const scalar r,
                const label seed,
                const bool ofStatic
            ) const;

            //- Add the sphere's shares of the cells without static solid
            //  to the weights of the particles at static solid on any
            //  rank (their sum to rStatic's z)
            void addFreeShares
            (
                const pointField& rx,
                const scalarField& rd,
                List<vector>& rStatic
            );

            //- Remove the cells with static solid from a spread; the sum
            //  of their weights
            scalar removeStatic
            (
                DynamicList<label>& cells,
                DynamicList<scalar>& weights
            ) const;

            //- The scales of a particle's weights at static solid: its
            //  spread's, its static cells', its free cells' shares (in
            //  that order); false if it has nowhere to go
            static bool splitScales
            (
                const scalar spreadFree,
                const vector& sums,
                FixedList<scalar, 3>& scales
            );

            //- Mapped particle j's weights times their part's scale, the
            //  free cells' shares merged into the spread's
            void scaleWeights
            (
                const label j,
                const FixedList<scalar, 3>& scales
            );

            //- Normalise the weights of mapped particle j, whose spread
            //  weights sum to spreadFree over the ranks and whose split
            //  at the static solid sums to sums (the sphere's share in
            //  static cells, the spread's there, the sphere's share in the
            //  others); false if it has nowhere to go
            bool splitWeights
            (
                const label j,
                const scalar spreadFree,
                const vector& sums
            );

        //- Locate the routed particles (rtag: their tags, from route) in
        //  this mesh, of diameters d, spread as particles of diameters
        //  dMap
        void locate
        (
            const labelList& rtag,
            const pointField& x,
            const scalarField& d,
            const scalarField& dMap
        );

        //- The diameters by which the particles as now located (with the
        //  loose radius) are spread next (dMap): from d (packed) to d
        //  looseRadiusFactor (no other particle around), by the others'
        //  solid fraction at each; and those by which the fluid is
        //  sampled for them (dSample): the same with the loose end
        //  spreadScale times larger
        void mappingDiameters
        (
            const scalarField& d,
            const scalarField& spreadScale,
            scalarField& dMap,
            scalarField& dSample
        ) const;

        //- Per particle of this rank: how near it is to the edge of a
        //  dense mass, |sum w s (x_c - x_p)|/(R sum w s) over the cells
        //  within R of it, R twice the spread radius inside the mass of
        //  a particle of diameter d
        //  (weights w = V_c K(|x_c - x_p|/R), s the others' solid
        //  fraction sCells less its own share, each cell at its nearest
        //  periodic image): 0 inside a uniform mass, about 0.25 at a
        //  plane edge
        tmp<scalarField> edgeMoments
        (
            const scalarField& d,
            const scalarField& sCells
        ) const;

        //- Add the weights of cells to the lists of distinct cells
        //  allCells: to a cell's entry, or as a new one, in the order
        //  of accumulate and with its sums, in time linear in the sizes
        //  (a periodic image's kernel into the particle's)
        void merge
        (
            DynamicList<label>& allCells,
            DynamicList<scalar>& allWeights,
            const UList<label>& cells,
            const UList<scalar>& weights
        ) const;

        //- Add weight w of cell c: to its entry, or as a new one
        static void accumulate
        (
            DynamicList<label>& cells,
            DynamicList<scalar>& weights,
            const label c,
            const scalar w
        );

        //- Stop if particles are too large for the void fraction model
        //  (their number and largest diameter in cell lengths here)
        void checkSizes(label nTooLarge, scalar worstRatio) const;

        //- Normalise the weights by each particle's totals over the ranks
        //  (of weigh)
        void normalise
        (
            const List<vector>& rFound,
            const List<vector>& rStatic
        );

        //- Sum over the ranks, per particle of this rank
        template<class Type>
        void reverseSum(List<Type>& remote) const;

        //- Send per-particle values to the ranks that map them
        template<class Type>
        void distribute(List<Type>& local) const;


public:

    // Constructors

        //- Construct for the mesh with the void fraction model (whose
        //  settings are in dictName)
        particleMap
        (
            const fvMesh& mesh,
            const voidFractionModel& model,
            const fileName& dictName
        );

        //- No copy construct
        particleMap(const particleMap&) = delete;

        //- No copy assignment
        void operator=(const particleMap&) = delete;


    // Member Functions

        //- Say this when particles are too large for the model (e.g. that
        //  they are parcels, and how to make them smaller)
        void setSizeHint(const string& hint)
        {
            sizeHint_ = hint;
        }

        //- Route and locate this rank's particles (in tag order); stops if
        //  a particle is too large for the void fraction model.  With a
        //  kernel whose radius adapts to the neighbours, a particle is
        //  spread over its own radius, from the model's packed ratio to
        //  its loose one by the neighbours, and the fluid is sampled for
        //  it over the same radius with the loose ratio spreadScale times
        //  the model's (a parcel: its coarse-graining factor, so that its
        //  own wake is not much of what it samples; empty: 1, the spread)
        void update
        (
            const labelList& tag,
            const pointField& x,
            const scalarField& d,
            const scalarField& spreadScale = scalarField()
        );

        //- Fraction of each particle's volume found in the mesh (0 for a
        //  particle outside it)
        const scalarField& found() const
        {
            return found_;
        }

        //- The weighted average of value(celli) over each particle's
        //  sample of the fluid (only the particles' cells are visited)
        template<class Type, class CellValue>
        tmp<Field<Type>> averageOf(const CellValue& value) const;

        //- The weighted average of a cell field over each particle's
        //  sample of the fluid
        template<class Type>
        tmp<Field<Type>> average(const UList<Type>& cellValues) const
        {
            return averageOf<Type>
            (
                [&cellValues](const label celli) { return cellValues[celli]; }
            );
        }

        //- Per-particle amounts spread over their cells, per unit cell
        //  volume; with ofSample, with the weights of their sample of the
        //  fluid (the drag's reaction, exactly what average() samples)
        template<class Type>
        tmp<Field<Type>> spread
        (
            const UList<Type>& amounts,
            const bool ofSample = false
        ) const;

        //- Time in communication between the ranks so far
        scalar exchangeTime() const
        {
            return exchangeTime_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "particleMapTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
