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

#include "demVofTime.H"
#include "argList.H"
#include "OFstream.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "Pstream.H"
#include <fstream>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::demVof::demVofTime::recordName("demVofFoam");


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

bool Foam::demVof::demVofTime::written(const fileName& timeDir)
{
    return isFile(timeDir/"uniform"/"time");
}


Foam::dictionary Foam::demVof::demVofTime::readRecord
(
    const fileName& timeDir
)
{
    const fileName rec(timeDir/"uniform"/recordName);
    if (!isFile(rec))
    {
        return dictionary();
    }
    IFstream is(rec);
    return dictionary(is);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demVof::demVofTime::takePurge()
{
    keep_ = purgeWrite_;
    purgeWrite_ = 0;
}


bool Foam::demVof::demVofTime::truncated(const fileName& file)
{
    std::ifstream is(file.c_str(), std::ios::binary);
    if (!is.good())
    {
        return true;
    }

    std::string head(4096, '\0');
    is.read(&head[0], head.size());
    head.resize(is.gcount());
    if (head.find("FoamFile") == std::string::npos)
    {
        // Not an OpenFOAM file (nothing to check) unless it is empty
        return head.empty();
    }

    is.clear();
    is.seekg(0, std::ios::end);
    const std::streamoff size = is.tellg();
    const std::streamoff n = std::min<std::streamoff>(size, 256);
    std::string tail(n, '\0');
    is.seekg(size - n);
    is.read(&tail[0], n);

    return tail.find("// ******") == std::string::npos;
}


Foam::stringList Foam::demVof::demVofTime::defects
(
    const fileName& dir,
    const fileNameList& files
)
{
    DynamicList<string> bad;
    for (const fileName& f : files)
    {
        if (!isFile(dir/f))
        {
            bad.append(f + " (missing)");
        }
        else if (f.hasExt("gz"))
        {
            continue;
        }
        else if (truncated(dir/f))
        {
            bad.append(f + " (cut short)");
        }
    }
    return stringList(std::move(bad));
}


Foam::word Foam::demVof::demVofTime::newestComplete(const scalar t) const
{
    instantList times(this->times());
    forAllReverse(times, i)
    {
        if
        (
            times[i].value() < t
         && isFile(path()/times[i].name()/"uniform"/recordName)
        )
        {
            return times[i].name();
        }
    }
    return word::null;
}


void Foam::demVof::demVofTime::purge()
{
    if
    (
        keep_ > 0
     && (written_.empty() || written_.last() != timeName())
    )
    {
        written_.append(timeName());
    }

    while (keep_ > 0 && written_.size() > keep_)
    {
        rmDir(path()/written_[0]);
        written_.remove(0);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demVof::demVofTime::demVofTime
(
    const word& ctrlDictName,
    const argList& args
)
:
    Time(ctrlDictName, args),
    keep_(0),
    written_(),
    startRecord_()
{
    takePurge();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demVof::demVofTime::readDict()
{
    Time::readDict();
    takePurge();
}


void Foam::demVof::demVofTime::unrecorded
(
    const fileName& dir,
    const bool accept
) const
{
    if (accept)
    {
        WarningInFunction
            << "The start time " << dir << " has no completion record"
            << " (uniform/" << recordName << "); accepted as complete"
            << " (-acceptUnmarkedTime)" << endl;
        return;
    }

    const word newest(newestComplete(value()));
    FatalErrorInFunction
        << "The start time " << timeName() << " (" << dir << ") is"
        << " incomplete: it has no completion record uniform/"
        << recordName << "." << nl
        << "    Its write was interrupted (a kill, a crash, a full disk)"
        << " or it was written by another program." << nl;
    if (newest.size())
    {
        FatalError
            << "    The newest complete time is " << newest
            << ": continue from it with 'startFrom startTime; startTime "
            << newest << ";' in system/controlDict, or move "
            << timeName() << " out of the case." << nl;
    }
    else
    {
        FatalError
            << "    No earlier time of this case is complete." << nl;
    }
    FatalError
        << "    (A time written complete by another solver is accepted"
        << " with demVofFoam -acceptUnmarkedTime.)" << exit(FatalError);
}


void Foam::demVof::demVofTime::checkRecord
(
    const dictionary& record,
    const fileName& dir
) const
{
    const fileName rec(recordPath());

    if (!record.lookupOrDefault<bool>("complete", false))
    {
        FatalIOErrorInFunction(record)
            << "The completion record " << rec << " does not say"
            << " 'complete true;': the start time " << timeName()
            << " is incomplete" << exit(FatalIOError);
    }

    const scalar t = record.get<scalar>("time");
    if (mag(t - value()) > 1e-9*max(mag(t), scalar(1))*(1 + deltaTValue()))
    {
        FatalIOErrorInFunction(record)
            << "The completion record " << rec << " belongs to the time "
            << t << ", not to " << timeName() << ": this time directory was"
            << " copied or renamed from another time. Start from the time it"
            << " was written at" << exit(FatalIOError);
    }

    const stringList bad(defects(dir, record.get<fileNameList>("files")));
    if (bad.size())
    {
        FatalErrorInFunction
            << "The start time " << timeName() << " (" << dir << ") was"
            << " written complete but has lost files since: " << bad << nl
            << "    Restore them, or continue from another time"
            << exit(FatalError);
    }
}


void Foam::demVof::demVofTime::checkStartTime(const bool accept)
{
    const fileName dir(timePath());

    if (!written(dir))
    {
        // An initial state (set up by hand or by utilities): nothing to check
        return;
    }

    const dictionary record(readRecord(dir));

    if (record.empty())
    {
        unrecorded(dir, accept);
        return;
    }

    checkRecord(record, dir);
    startRecord_ = record;
}


Foam::fileName Foam::demVof::demVofTime::recordPath() const
{
    return timePath()/"uniform"/recordName;
}


void Foam::demVof::demVofTime::beginWrite() const
{
    const fileName rec(recordPath());
    if (exists(rec, false, false))
    {
        rm(rec);
    }
}


bool Foam::demVof::demVofTime::writeRecordFile
(
    const UList<fileName>& files,
    const dictionary& couplingRecord
) const
{
    dictionary record;
    record.add("complete", true);
    record.add("time", value());
    record.add("timeName", timeName());
    record.add("timeIndex", timeIndex());
    record.add("nProcs", Pstream::nProcs());
    record.add("files", fileNameList(files));
    if (couplingRecord.size())
    {
        record.add("particles", couplingRecord);
    }

    const fileName rec(recordPath());
    const fileName tmp(rec + ".tmp");
    bool written = false;
    {
        OFstream os(tmp);
        os.precision(17);
        record.write(os, false);
        os.flush();
        written = os.good();
    }
    written = written && mv(tmp, rec);
    if (written)
    {
        IFstream is(rec);
        written =
            is.good()
         && dictionary(is).lookupOrDefault<bool>("complete", false);
    }
    if (!written)
    {
        Pout<< "--> demVofFoam: cannot write the completion record "
            << rec << endl;
    }
    return written;
}


void Foam::demVof::demVofTime::endWrite
(
    const bool ok,
    const dictionary& couplingRecord
)
{
    const fileName dir(timePath());

    // Every file of this time on this rank, each complete
    DynamicList<fileName> files;
    for (const fileName& f : readDir(dir, fileName::FILE))
    {
        files.append(f);
    }
    files.append("uniform/time");
    const stringList bad(defects(dir, files));

    bool written = ok && bad.empty();
    if (!written)
    {
        Pout<< "--> demVofFoam: writing " << dir << " failed";
        if (bad.size())
        {
            Pout<< ": " << bad;
        }
        Pout<< endl;
    }

    // The record, to a temporary name, then renamed
    if (returnReduce(written, andOp<bool>()))
    {
        written = writeRecordFile(files, couplingRecord);
    }

    if (!returnReduce(written, andOp<bool>()))
    {
        const word newest(newestComplete(value()));
        FatalErrorInFunction
            << "Writing time " << timeName() << " failed (messages of the"
            << " ranks above): is the disk full, or the case not writable?"
            << nl << "    " << timeName() << " is left incomplete (no"
            << " completion record). "
            << (
                   newest.size()
                 ? "The last complete time, " + newest + ", is as it was."
                 : string("No earlier time is complete.")
               )
            << exit(FatalError);
    }

    purge();
}


// ************************************************************************* //
