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

#include "solidRegion.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::demVof::solidRegion>
Foam::demVof::solidRegion::New(const dictionary& dict)
{
    const word regionType(dict.get<word>("type"));

    Info<< "Region " << dict.dictName() << ": " << regionType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(regionType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown region type '" << regionType << "' (keyword 'type'"
            << " in " << dict.name() << ")" << nl
            << "Valid types are : "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return autoPtr<solidRegion>(cstrIter()(dict));
}


// ************************************************************************* //
