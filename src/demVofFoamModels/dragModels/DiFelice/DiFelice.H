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
    Foam::demVof::dragModels::DiFelice

Description
    Di Felice (1994) drag with the voidage function eps^-chi, written for
    the pressure-force formulation (Zhou et al. 2010, model A):

        F_d = 1/2 C_D0 rho (pi d^2/4) eps^2 |U_r| U_r eps^(1 - chi)
        C_D0 = (0.63 + 4.8/sqrt(Re))^2
        chi = 3.7 - 0.65 exp(-(1.5 - log10(Re))^2/2)

    so that K = 3/4 C_D0 rho eps^(3 - chi) |U_r|/d, Re = eps rho |U_r| d/mu.

    References:
    \verbatim
        Di Felice, R. (1994).  The voidage function for fluid-particle
        interaction systems.  Int. J. Multiphase Flow 20, 153-159.

        Zhou, Z.Y., Kuang, S.B., Chu, K.W., Yu, A.B. (2010).
        J. Fluid Mech. 661, 482-510.
    \endverbatim

Usage
    In constant/couplingProperties:
    \verbatim
    drag
    {
        type    DiFelice;
    }
    \endverbatim

SourceFiles
    DiFelice.C

\*---------------------------------------------------------------------------*/

#ifndef dragModels_DiFelice_H
#define dragModels_DiFelice_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                           Class DiFelice Declaration
\*---------------------------------------------------------------------------*/

class DiFelice
:
    public dragModel
{
public:

    //- Runtime type information
    TypeName("DiFelice");


    // Constructors

        //- Construct from dictionary
        explicit DiFelice(const dictionary& dict);


    //- Destructor
    virtual ~DiFelice() = default;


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
