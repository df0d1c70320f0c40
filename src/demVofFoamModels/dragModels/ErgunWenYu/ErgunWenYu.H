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
    Foam::demVof::dragModels::ErgunWenYu

Description
    The paper's drag (eq. 5-6, after Kawaguchi, Tanaka & Tsuji 1992):
    Ergun for eps_p <= 0.8, Wen-Yu above, switched (discontinuously, as
    published) at eps_p = 0.8; the default.

    Eq. 5 as printed is a force per unit fluid volume; multiplied by eps_p
    it is the coefficient per unit cell volume that this momentum equation
    needs (the Ergun branch is then Gidaspow's and gives the Ergun pressure
    drop of a fixed bed, the Wen-Yu branch the single-sphere drag as eps_p
    tends to 1).  Per unit particle volume:

        eps_p <= 0.8:  K = 150 (1 - eps_p) mu/(eps_p d^2) + 1.75 rho |U_r|/d
        eps_p >  0.8:  K = 3/4 C_D rho |U_r|/d eps_p^-1.7

    with C_D = 24 (1 + 0.15 Re^0.687)/Re for Re <= 1000 and 0.43 above
    (eq. 6), Re = eps_p rho |U_r| d/mu.

    References:
    \verbatim
        Ergun, S. (1952).  Fluid flow through packed columns.
        Chem. Eng. Prog. 48, 89-94.

        Wen, C.Y., Yu, Y.H. (1966).  Mechanics of fluidization.
        Chem. Eng. Prog. Symp. Ser. 62, 100-111.

        Kawaguchi, T., Tanaka, T., Tsuji, Y. (1992).  Numerical simulation
        of fluidized bed using the discrete element method (the case of
        spouting bed).  Trans. JSME B 58(551), 2119-2125.
    \endverbatim

Usage
    In constant/couplingProperties:
    \verbatim
    drag
    {
        type    ErgunWenYu;
    }
    \endverbatim

SourceFiles
    ErgunWenYu.C

\*---------------------------------------------------------------------------*/

#ifndef dragModels_ErgunWenYu_H
#define dragModels_ErgunWenYu_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                           Class ErgunWenYu Declaration
\*---------------------------------------------------------------------------*/

class ErgunWenYu
:
    public dragModel
{
public:

    //- Runtime type information
    TypeName("ErgunWenYu");


    // Constructors

        //- Construct from dictionary
        explicit ErgunWenYu(const dictionary& dict);


    //- Destructor
    virtual ~ErgunWenYu() = default;


    // Member Functions

        //- Drag coefficient per unit particle volume [kg/m^3/s]
        virtual scalar K
        (
            const scalar epsP,
            const scalar d,
            const scalar rho,
            const scalar mu,
            const scalar magUr
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
