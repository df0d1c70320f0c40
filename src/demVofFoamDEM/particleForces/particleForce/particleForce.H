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
    Foam::demVof::particleForce

Description
    Run-time selectable fluid force on the particles besides drag, from the
    fluid state averaged over each particle's cells: the pressure-gradient
    (buoyancy) force and added mass.

    A force may return a reaction that the fluid receives explicitly in
    the next step (added mass); the pressure-gradient force has none, the
    fluid's share of grad(p) being -eps grad(p) in its own equation.

SourceFiles
    particleForce.C
    particleForceNew.C

\*---------------------------------------------------------------------------*/

#ifndef particleForce_H
#define particleForce_H

#include "dictionary.H"
#include "vectorField.H"
#include "scalarField.H"
#include "labelList.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{

/*---------------------------------------------------------------------------*\
                         Class particleForce Declaration
\*---------------------------------------------------------------------------*/

class particleForce
{
public:

    //- What a force sees of each particle (this rank's particles)
    struct state
    {
        const labelList& tag;
        const scalarField& volume;
        const vectorField& Up;
        const vectorField& Uf;
        const vectorField& gradp;
        const scalarField& rhoF;
        const scalarField& rhoP;
        const vector g;
        const scalar deltaT;
    };


protected:

    // Protected Data

        //- The model's dictionary
        const dictionary dict_;


public:

    //- Runtime type information
    TypeName("particleForce");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            particleForce,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the model's dictionary
        explicit particleForce(const dictionary& dict);

        //- No copy construct
        particleForce(const particleForce&) = delete;

        //- No copy assignment
        void operator=(const particleForce&) = delete;


    // Selectors

        //- Select by name
        static autoPtr<particleForce> New
        (
            const word& modelType,
            const dictionary& dict
        );


    //- Destructor
    virtual ~particleForce() = default;


    // Member Functions

        //- Does the force depend on the others (drag, pressure gradient:
        //  those added before it)?  Such forces are added last
        virtual bool afterOthers() const
        {
            return false;
        }

        //- Add the force on each particle to F, and what the fluid must
        //  receive back explicitly to reaction
        virtual void add
        (
            const state& s,
            vectorField& F,
            vectorField& reaction
        ) = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
