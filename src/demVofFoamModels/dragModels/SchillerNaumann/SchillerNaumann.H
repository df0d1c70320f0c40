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
    Foam::demVof::dragModels::SchillerNaumann

Description
    Drag of a lone sphere (Schiller and Naumann 1933), no voidage
    correction:

        K = 3/4 C_D rho |U_r|/d,  C_D = 24 (1 + 0.15 Re^0.687)/Re (Re <= 1000)
                                        0.44 (Re > 1000)

    with the particle Reynolds number Re = rho |U_r| d/mu.  For dilute
    flow and single particles.

    References:
    \verbatim
        Schiller, L., Naumann, A. (1933).  Ueber die grundlegenden
        Berechnungen bei der Schwerkraftaufbereitung.  Z. Ver. Dtsch.
        Ing. 77, 318-320.
    \endverbatim

Usage
    In constant/couplingProperties:
    \verbatim
    drag
    {
        type    SchillerNaumann;
    }
    \endverbatim

SourceFiles
    SchillerNaumann.C

\*---------------------------------------------------------------------------*/

#ifndef dragModels_SchillerNaumann_H
#define dragModels_SchillerNaumann_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                           Class SchillerNaumann Declaration
\*---------------------------------------------------------------------------*/

class SchillerNaumann
:
    public dragModel
{
public:

    //- Runtime type information
    TypeName("SchillerNaumann");


    // Constructors

        //- Construct from dictionary
        explicit SchillerNaumann(const dictionary& dict);


    //- Destructor
    virtual ~SchillerNaumann() = default;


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
