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
    Foam::functionObjects::surfaceElevation

Group
    grpFieldFunctionObjects

Description
    Wave gauges: the free-surface elevation at given horizontal positions,
    written every time the function object runs (one row per time, one
    column per gauge), without post-processing the fields.

    At each gauge the vertical line through the mesh is cut, once, into its
    chords through the cells; the surface height is

        h = z_entry + sum_cells(l_c)

    with z_entry the lowest point of the line inside the mesh (the bottom,
    or the slope surface when solid cells are removed) and l_c the liquid
    part of the chord in cell c: all of it (alpha = 1), none (alpha = 0),
    or, in a cell the surface cuts, the part below the horizontal plane
    that leaves the cell's liquid volume alpha V below it (found by
    bisection on the cell's exact volume under a plane).  That is exact for
    a horizontal surface in any convex cell, inclined or sheared ones of a
    body-fitted mesh included.  In a right prism (horizontal top and
    bottom, vertical sides: every cell of a Cartesian grid) the volume under
    a plane is linear in its height, and the liquid part is alpha times the
    chord, taken without the bisection (the bisection cost 23 ms a step
    for lituyaBay's four gauges, a tenth of the run).  The line is assumed
    filled with liquid from below (no air below the surface).  The
    elevation written is h - stillLevel.

    "Vertical" is opposite to gravity (constant/g) unless direction is
    given.  Gauges are moved by 1e-9 of the mesh size off cell faces and
    edges so that no chord is counted twice.

    Output: postProcessing/<name>/<startTime>/surfaceElevation.dat

Usage
    \verbatim
    gauges
    {
        type            surfaceElevation;
        libs            ("libdemVofFoamFunctionObjects.so");
        alpha           alpha.water;        // default alpha.water
        stillLevel      0.26;               // default 0
        locations       ((0.242 0.05 0) (1.827 0.05 0));
        writeControl    timeStep;
        writeInterval   1;
    }
    \endverbatim

SourceFiles
    surfaceElevation.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_surfaceElevation_H
#define functionObjects_surfaceElevation_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "pointField.H"
#include "FixedList.H"
#include "cell.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                      Class surfaceElevation Declaration
\*---------------------------------------------------------------------------*/

class surfaceElevation
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private Data

        //- Name of the liquid fraction field
        word alphaName_;

        //- Upward unit vector
        vector up_;

        //- Reference level subtracted from the height
        scalar stillLevel_;

        //- Gauge positions
        pointField locations_;

        //- Cells cut by each gauge line (this processor)
        List<labelList> cells_;

        //- Chord lengths in those cells
        List<scalarList> lengths_;

        //- Per gauge, the height where the line enters each of its cells
        List<scalarList> lows_;

        //- Lowest height of each line inside the mesh (all processors)
        scalarList entry_;

        //- Per gauge and cell, the heights of the cell's lowest and
        //  highest points
        List<List<FixedList<scalar, 2>>> cellRange_;

        //- Per gauge and cell: is the cell a right prism along up?
        List<boolList> prism_;


    // Private Member Functions

        //- Cut every gauge line into chords through the cells
        void calcChords();

        //- Does the cell's horizontal extent hold the vertical line at
        //  (p1, p2) in the horizontal unit vectors e1, e2?
        bool meetsLine
        (
            const cell& c,
            const vector& e1,
            const vector& e2,
            const scalar p1,
            const scalar p2
        ) const;

        //- Where the vertical line through p enters and leaves the cell
        //  (distances along up from p); false if it misses it
        bool chord
        (
            const cell& c,
            const point& p,
            scalar& tMin,
            scalar& tMax
        ) const;

        //- The cell's lowest and highest point along up
        FixedList<scalar, 2> verticalRange(const cell& c) const;

        //- Is the cell a right prism along up: every point at its lowest
        //  or highest height, every face triangle horizontal or vertical?
        bool rightPrism
        (
            const cell& c,
            const FixedList<scalar, 2>& range
        ) const;

        //- Liquid part of the chord of gauge gaugei in its i-th cell, of
        //  liquid fraction a: the chord below the horizontal plane that
        //  leaves a times the cell's volume under it
        scalar liquidChord
        (
            const label gaugei,
            const label i,
            const scalar a
        ) const;

        //- Header of the output file
        void writeFileHeader(Ostream& os);


public:

    //- Runtime type information
    TypeName("surfaceElevation");


    // Constructors

        //- Construct from Time and dictionary
        surfaceElevation
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~surfaceElevation() = default;


    // Member Functions

        //- Read the settings
        virtual bool read(const dictionary& dict);

        //- Nothing to do between writes
        virtual bool execute();

        //- Compute and write the elevations
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
