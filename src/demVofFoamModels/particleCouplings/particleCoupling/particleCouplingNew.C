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

\*---------------------------------------------------------------------------*/

#include "particleCoupling.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::demVof::particleCoupling>
Foam::demVof::particleCoupling::New
(
    const word& modelType,
    const fvMesh& mesh,
    const dictionary& couplingDict
)
{
    Info<< "Selecting particle coupling " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(couplingDict)
            << "Unknown particle coupling '" << modelType
            << "' (keyword 'particles' in " << couplingDict.name() << ")"
            << nl << nl
            << "Valid choices are : " << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return autoPtr<particleCoupling>(cstrIter()(mesh, couplingDict));
}


// ************************************************************************* //
