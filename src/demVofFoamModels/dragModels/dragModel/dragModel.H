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
    Foam::demVof::dragModel

Description
    Run-time selectable fluid-particle drag law.

    Every model returns K, the drag coefficient per unit particle volume
    [kg/m^3/s]: a particle of volume V_p in fluid of intrinsic (interstitial)
    velocity U_f feels the drag

        F_d = V_p K (U_f - U_p)

    and the fluid of a cell of volume V receives -sum(F_d)/V.  Summed over
    the particles of a region of solid fraction s_p this is the volumetric
    coefficient beta = s_p K of the momentum equation written per unit cell
    volume with the pressure force -eps grad(p) (Zhou et al. 2010, model A),
    in which the particle also feels -V_p grad(p).

    The void fraction passed in is eps_p, the void fraction of the part of
    the cell not taken by static solid; Re = eps_p rho |U_f - U_p| d / mu
    unless a model says otherwise.

    Reference:
    \verbatim
        Zhou, Z.Y., Kuang, S.B., Chu, K.W., Yu, A.B. (2010).
        Discrete particle simulation of particle-fluid flow: model
        formulations and their applicability.  J. Fluid Mech. 661, 482-510.
    \endverbatim

SourceFiles
    dragModel.C
    dragModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef dragModel_H
#define dragModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{

/*---------------------------------------------------------------------------*\
                          Class dragModel Declaration
\*---------------------------------------------------------------------------*/

class dragModel
{
protected:

    // Protected Data

        //- The model's dictionary
        const dictionary dict_;


    // Protected Member Functions

        //- Single-sphere C_D*Re of eq. 6 (Schiller-Naumann below Re = 1000,
        //  C_D = 0.43 above it); finite as Re goes to zero
        static scalar CdReSN(const scalar Re, const scalar CdNewton);


public:

    //- Runtime type information
    TypeName("dragModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            dragModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the model's dictionary
        explicit dragModel(const dictionary& dict);

        //- No copy construct
        dragModel(const dragModel&) = delete;

        //- No copy assignment
        void operator=(const dragModel&) = delete;


    // Selectors

        //- Select from the "type" entry of dict (default ErgunWenYu)
        static autoPtr<dragModel> New(const dictionary& dict);


    //- Destructor
    virtual ~dragModel() = default;


    // Member Functions

        //- Drag coefficient per unit particle volume [kg/m^3/s]
        //  \param epsP   void fraction of the non-static part of the cell
        //  \param d      particle diameter [m]
        //  \param rho    fluid (mixture) density [kg/m^3]
        //  \param mu     fluid (mixture) dynamic viscosity [Pa s]
        //  \param magUr  |U_f - U_p| [m/s]
        virtual scalar K
        (
            const scalar epsP,
            const scalar d,
            const scalar rho,
            const scalar mu,
            const scalar magUr
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
