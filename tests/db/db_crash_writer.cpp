// Test helper for tst_db_crash: writes runs index, index+1, ... into a store
// until it is killed, and reports each durable step on stdout, flushed:
//   begin <index> <uuid>
//   step <uuid> <count of committed steps>
//   finished <index> <uuid>
#include "db_test_support.h"

#include "imualign/db/sqlite_store.h"

#include <QCoreApplication>

#include <cstdio>

using namespace imualign::db;
using namespace imualign::db::test;

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    if (argc != 3) {
        std::fprintf(stderr, "usage: db_crash_writer DB FIRST_INDEX\n");
        return 2;
    }
    try {
        SqliteStore store({QString::fromLocal8Bit(argv[1])});
        for (int index = std::atoi(argv[2]);; ++index) {
            const QString uuid = store.beginRun(headerFor(index));
            std::printf("begin %d %s\n", index, qPrintable(uuid));
            std::fflush(stdout);
            int committed = 0;
            for (int slot = 0; slot < kUnitsPerRun; ++slot)
                for (int seq = 0; seq < kStepsPerUnit; ++seq) {
                    store.addStep(uuid, stepFor(index, slot, seq));
                    std::printf("step %s %d\n", qPrintable(uuid), ++committed);
                    std::fflush(stdout);
                }
            store.finishRun(uuid, outcomeFor(index));
            std::printf("finished %d %s\n", index, qPrintable(uuid));
            std::fflush(stdout);
        }
    } catch (const StoreError &e) {
        std::fprintf(stderr, "db_crash_writer: %s\n", e.what());
        return 3;
    }
}
