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
    Foam::demVof::dragModels::blendedErgunWenYu

Description
    The Ergun and Wen-Yu branches of the paper's drag (see ErgunWenYu)
    blended smoothly across eps_p = 0.8 with the weight of Huilin and
    Gidaspow (2003):

        phi = 1/2 + arctan(262.5 (eps_p - 0.8))/pi
        K   = (1 - phi) K_Ergun + phi K_WenYu

    References:
    \verbatim
        Huilin, L., Gidaspow, D. (2003).  Hydrodynamics of binary
        fluidization in a riser: CFD simulation using two granular
        temperatures.  Chem. Eng. Sci. 58, 3777-3792.
    \endverbatim

Usage
    In constant/couplingProperties:
    \verbatim
    drag
    {
        type    blendedErgunWenYu;
    }
    \endverbatim

SourceFiles
    blendedErgunWenYu.C

\*---------------------------------------------------------------------------*/

#ifndef dragModels_blendedErgunWenYu_H
#define dragModels_blendedErgunWenYu_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                           Class blendedErgunWenYu Declaration
\*---------------------------------------------------------------------------*/

class blendedErgunWenYu
:
    public dragModel
{
public:

    //- Runtime type information
    TypeName("blendedErgunWenYu");


    // Constructors

        //- Construct from dictionary
        explicit blendedErgunWenYu(const dictionary& dict);


    //- Destructor
    virtual ~blendedErgunWenYu() = default;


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
