// Test helper for the central-database tests and bench: one station process
// writing generated runs into its own SQLite store through the SqliteStore
// API (faster than simulated calibrations), with station-level events and a
// late event after some runs. Reports each finished run on stdout, flushed:
//   finished <index> <uuid>
// Usage: central_station DB STATION_ID FIRST_INDEX COUNT [--no-sync]
#include "db_test_support.h"

#include "imualign/db/sqlite_store.h"

#include <QCoreApplication>

#include <cstdio>
#include <cstring>

using namespace imualign::db;
using namespace imualign::db::test;

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    if (argc < 5) {
        std::fprintf(stderr, "usage: central_station DB STATION_ID FIRST_INDEX COUNT [--no-sync]\n");
        return 2;
    }
    const QString station = QString::fromLocal8Bit(argv[2]);
    const int first = std::atoi(argv[3]);
    const int count = std::atoi(argv[4]);
    const bool no_sync = argc > 5 && std::strcmp(argv[5], "--no-sync") == 0;
    try {
        SqliteOptions options;
        options.path = QString::fromLocal8Bit(argv[1]);
        options.synchronous_full = !no_sync;
        SqliteStore store(options);
        store.addEvent({}, QStringLiteral("station-start"), QStringLiteral("station"),
                       QStringLiteral("%1 generating %2 run(s)").arg(station).arg(count));
        for (int index = first; index < first + count; ++index) {
            RunHeader h = headerFor(index, station);
            h.fixture_id = station + QStringLiteral("-fx");
            const QString uuid = store.beginRun(h);
            for (int seq = 0; seq < kStepsPerUnit; ++seq) {
                std::vector<StepRecord> table_step;
                for (int slot = 0; slot < kUnitsPerRun; ++slot)
                    table_step.push_back(stepFor(index, slot, seq));
                store.addSteps(uuid, table_step);
            }
            store.finishRun(uuid, outcomeFor(index));
            if (index % 3 == 0)  // an audit entry after the run finished
                store.addEvent(uuid, QStringLiteral("review"), QStringLiteral("operator 1"), QStringLiteral("checked"));
            std::printf("finished %d %s\n", index, qPrintable(uuid));
            std::fflush(stdout);
        }
        store.addEvent({}, QStringLiteral("station-stop"), QStringLiteral("station"), QStringLiteral("done"));
    } catch (const StoreError &e) {
        std::fprintf(stderr, "central_station: %s\n", e.what());
        return 3;
    }
    return 0;
}
