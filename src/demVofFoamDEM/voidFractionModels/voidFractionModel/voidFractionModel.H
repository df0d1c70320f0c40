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
    Foam::demVof::voidFractionModel

Description
    Run-time selectable mapping of particles to the particle solid fraction
    of the cells.

    A model gives each particle of radius r at x weights over the cells,
    within a spread radius R(r, Delta) (Delta the largest cell length):
    the sub-volume models put fractions f_k (sum 1) at points x + R p_k
    (p_k fixed in the unit ball) and a point's fraction goes to the cell it
    falls in; the kernel model weights the cells within R smoothly.  The
    weights of all ranks are renormalised together, so the volume of every
    particle whose centre is in the mesh is mapped exactly, and the share
    that falls outside (into a wall) goes to the rest.  Translational
    periodic patches are honoured: a particle near one maps into the cells
    across it.  The same weights average the fluid velocity,
    void fraction, density, viscosity and pressure gradient seen by the
    particle, and spread its drag over the cells, so the fluid receives
    exactly the opposite of the drag on the particles (a parcel's sample
    and drag have weights of their own, with the loose end f times wider:
    particleMap).

    Models: centre (all at the centre), divided (the sphere itself cut
    into 29 equal parts), kernel (the volume spread smoothly over the
    cells within a larger sphere, for particles as large as cells or
    larger, and wherever d(eps)/dt must stay smooth; the default).

    The sub-volume point set of nShells equal-volume shells around a
    central ball, nDirections points per shell on a spiral of the sphere
    rotated from shell to shell, each point at the median radius of its
    shell, is shared by the models.

SourceFiles
    voidFractionModel.C
    voidFractionModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef voidFractionModel_H
#define voidFractionModel_H

#include "dictionary.H"
#include "DynamicList.H"
#include "pointField.H"
#include "scalarField.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{

class cellLocator;

/*---------------------------------------------------------------------------*\
                      Class voidFractionModel Declaration
\*---------------------------------------------------------------------------*/

class voidFractionModel
{
protected:

    // Protected Data

        //- Sub-volume points in the unit ball
        pointField unitPoints_;

        //- Their volume fractions (sum 1)
        scalarField fractions_;


    // Protected Member Functions

        //- Equal-volume points: a central ball and nShells shells of
        //  nDirections points each
        void setBallPoints(const label nShells, const label nDirections);


public:

    //- Runtime type information
    TypeName("voidFractionModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            voidFractionModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the voidFraction dictionary
        explicit voidFractionModel(const dictionary& dict);

        //- No copy construct
        voidFractionModel(const voidFractionModel&) = delete;

        //- No copy assignment
        void operator=(const voidFractionModel&) = delete;


    // Selectors

        //- Select from the "type" entry (default kernel)
        static autoPtr<voidFractionModel> New(const dictionary& dict);


    //- Destructor
    virtual ~voidFractionModel() = default;


    // Member Functions

        //- Sub-volume points in the unit ball
        const pointField& unitPoints() const
        {
            return unitPoints_;
        }

        //- Their volume fractions
        const scalarField& fractions() const
        {
            return fractions_;
        }

        //- Radius over which the volume of a particle of radius r is
        //  spread, in a cell of length Delta
        virtual scalar spreadRadius
        (
            const scalar r,
            const scalar Delta
        ) const = 0;

        //- Largest particle diameter, in cell lengths, the model is meant
        //  for
        virtual scalar maxDiameterRatio() const = 0;

        //- Farthest distance from its centre at which a particle of
        //  radius r gives volume to a cell
        virtual scalar reach(const scalar r, const scalar Delta) const;

        //- Spread radius of a loose particle over a packed one's (1: the
        //  radius does not depend on the neighbours)
        virtual scalar looseRadiusFactor() const
        {
            return 1;
        }

        //- Solid fraction of the other particles around a particle at and
        //  above which it counts as packed
        virtual scalar packedFraction() const
        {
            return 1;
        }

        //- Packed spread radius inside a dense mass over the packed one
        //  at its edge (1: the same everywhere)
        virtual scalar interiorRatio() const
        {
            return 1;
        }

        //- Normalised first moment of the others' solid fraction around a
        //  particle at and above which it counts as at a dense edge
        virtual scalar edgeMoment() const
        {
            return 1;
        }

        //- Does the particle's volume go into cells with static solid by
        //  the part of the particle's own sphere they hold (sampled), the
        //  spread part only into cells without?  (particleMap)
        virtual bool splitsAtStaticSolid() const
        {
            return false;
        }

        //- Unnormalised weights of the cells of this rank that receive the
        //  volume of a particle at x with spread radius R (centreCell: the
        //  cell of this rank holding x, or -1); the weights of all ranks
        //  are normalised together afterwards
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

} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
