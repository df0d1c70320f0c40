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
    Foam::demVof::demVofTime

Description
    OpenFOAM's Time, with write times that are complete or recognisably
    incomplete.

    A write time is complete when its completion record,
    \<time\>/uniform/demVofFoam, is there: written last, after every field,
    the grains and LIGGGHTS' restart were written and checked on every
    rank, to a temporary name and then renamed.  The record is removed
    before a time directory is written again.  It travels with the time
    directory through OpenFOAM's own tools (reconstructPar copies
    processor0's uniform/, decomposePar links or copies uniform/), and so
    does LIGGGHTS' restart, \<time\>/uniform/DEM/liggghts.restart.

    The record holds the time, the files of the directory (each of which
    must be there and end with OpenFOAM's closing divider), and what the
    particle coupling wrote (for DEM: the grain count, LIGGGHTS' step and
    checksums of the restart file and of the grains).

    purgeWrite is done here, after the record: an older time is removed
    only once a newer one is complete.

    Starting from a written time (one with uniform/time) needs its record;
    without it the run stops before anything is read, names the time, what
    is missing and the newest complete time.  demVofFoam -acceptUnmarkedTime
    accepts a time written complete by another solver.

SourceFiles
    demVofTime.C

\*---------------------------------------------------------------------------*/

#ifndef demVofTime_H
#define demVofTime_H

#include "Time.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demVof
{

/*---------------------------------------------------------------------------*\
                         Class demVofTime Declaration
\*---------------------------------------------------------------------------*/

class demVofTime
:
    public Time
{
    // Private Data

        //- purgeWrite of controlDict (OpenFOAM's own purge is switched off)
        label keep_;

        //- Complete write times of this run, oldest first, for the purge
        DynamicList<word> written_;

        //- The completion record of the start time (empty if none)
        dictionary startRecord_;


    // Private Member Functions

        //- Take purgeWrite over from Time
        void takePurge();

        //- Is the file an OpenFOAM file cut short (no closing divider)?
        static bool truncated(const fileName& file);

        //- The OpenFOAM files of a time directory that lack their closing
        //  divider, or of the list that are missing
        static stringList defects
        (
            const fileName& dir,
            const fileNameList& files
        );

        //- The newest complete time of this case before time t, or ""
        word newestComplete(const scalar t) const;

        //- Remove the oldest complete times beyond purgeWrite
        void purge();

        //- Stop on a start time written without a completion record,
        //  unless accepted (-acceptUnmarkedTime)
        void unrecorded(const fileName& dir, const bool accept) const;

        //- Stop if the start time's record is not complete, not of this
        //  time, or its files are no longer as written
        void checkRecord(const dictionary& record, const fileName& dir) const;

        //- Write this time's completion record (to a temporary name, then
        //  renamed, then read back); false if it could not be
        bool writeRecordFile
        (
            const UList<fileName>& files,
            const dictionary& couplingRecord
        ) const;


public:

    //- The completion record's name in \<time\>/uniform
    static const word recordName;


    // Static Member Functions

        //- Was the time directory written by a run (has uniform/time)?
        static bool written(const fileName& timeDir);

        //- The completion record of a time directory (empty if none)
        static dictionary readRecord(const fileName& timeDir);


    // Constructors

        //- Construct as Time from the command line
        demVofTime(const word& ctrlDictName, const argList& args);


    //- Destructor
    virtual ~demVofTime() = default;


    // Member Functions

        //- Read controlDict (purgeWrite kept here)
        virtual void readDict();

        //- Check the start time: a written time needs its completion
        //  record, the files it lists and its time.  Stops the run with a
        //  message otherwise (unless accept)
        void checkStartTime(const bool accept);

        //- The completion record of the start time (empty if it is an
        //  initial state)
        const dictionary& startRecord() const
        {
            return startRecord_;
        }

        //- The completion record path of the current time
        fileName recordPath() const;

        //- Before this time is written: remove its old record
        void beginWrite() const;

        //- After this time was written (ok on this rank): check the files
        //  on every rank, write the record with the coupling's part, purge.
        //  A failure stops the run, naming the time and the file; the
        //  last complete time stays as it was
        void endWrite(const bool ok, const dictionary& couplingRecord);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace demVof
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
