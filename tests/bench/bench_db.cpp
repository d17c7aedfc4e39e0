// Benchmark of the SQLite results store on a generated production history.
//
//   build/bin/bench_db [--db PATH] [--runs N]      (default /tmp/imualign-bench.sqlite, 1000000 runs)
//
// Generates (once; reused when present with the same run count) N runs of 4
// units each over one year on 10 stations, with results and the daily yield
// aggregate (bulk-loaded with synchronous=OFF; no steps in the history, and
// placeholder chain hashes: this file is for timing queries, not for `db check`).
// Then, through the real store (WAL, synchronous=FULL): open time, unit
// history and latest-matrix lookups for random serials, daily yield over the
// year, and full run writes (begin, 28 steps, finish) on the station's disk.
// Goals: lookups < 10 ms, yearly daily yield < 200 ms, a run's write < 20 ms.
#include "imualign/db/sqlite_store.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace imualign::db;
using Clock = std::chrono::steady_clock;

namespace {

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

struct Summary {
    double median, p99, max;
};

Summary summarize(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return {v[v.size() / 2], v[std::min(v.size() - 1, size_t(std::ceil(0.99 * v.size())) - 1)], v.back()};
}

const QDateTime kYearStart(QDate(2026, 1, 1), QTime(0, 0), Qt::UTC);

QString serialOf(qint64 unit) { return QStringLiteral("SN%1").arg(unit, 8, 10, QLatin1Char('0')); }

void exec(QSqlQuery &q, const char *what)
{
    if (!q.exec()) {
        std::fprintf(stderr, "bench_db: %s: %s\n", what, qPrintable(q.lastError().text()));
        std::exit(3);
    }
}

void generate(const QString &path, qint64 runs)
{
    QFile::remove(path);
    QFile::remove(path + "-wal");
    QFile::remove(path + "-shm");
    { SqliteStore create({path}); }  // schema through the real migrations
    QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", "gen");
    db.setDatabaseName(path);
    db.open();
    QSqlQuery(db).exec("PRAGMA synchronous = OFF");
    for (int s = 1; s <= 10; ++s) {
        QSqlQuery(db).exec(QStringLiteral("INSERT INTO stations VALUES ('st-%1', '', '2026-01-01T00:00:00.000Z')").arg(s, 2, 10, QLatin1Char('0')));
        QSqlQuery(db).exec(QStringLiteral("INSERT INTO fixtures VALUES ('fx-%1', 'st-%1', 4, '')").arg(s, 2, 10, QLatin1Char('0')));
    }
    QSqlQuery unit(db), run(db), ru(db), res(db), seal(db), yield(db);
    unit.prepare("INSERT OR IGNORE INTO units VALUES (?, 'ADIS16485', 'BMLZ', ?)");
    run.prepare("INSERT INTO runs (id, uuid, station_id, fixture_id, operator, software_version, source_revision, "
                "profile_name, profile_version, profile_sha256, limits_version, station_config_sha256, started_utc, "
                "status, writer_host, writer_pid, writer_start_ticks) VALUES (?, ?, ?, ?, 'op', '0.1.0', 'bench', "
                "'default', '1', 'x', 'L1', 'y', ?, 'running', 'bench', 0, 0)");
    ru.prepare("INSERT INTO run_units (run_id, slot, serial, verdict) VALUES (?, ?, ?, 'pending')");
    QString marks;
    for (int k = 0; k < 2 + 27 + 3 + 6 + 3 + 5; ++k)
        marks += k ? ", ?" : "?";
    res.prepare(QStringLiteral("INSERT INTO results VALUES (%1)").arg(marks));
    QSqlQuery verdict(db);
    verdict.prepare("UPDATE run_units SET verdict = ? WHERE run_id = ? AND slot = ?");
    seal.prepare("UPDATE runs SET status = ?, ended_utc = ?, chain_seq = ?, chain_hash = 'bulk' WHERE id = ?");
    yield.prepare("INSERT INTO yield_daily VALUES (?, ?, ?, ?, 1, ?) ON CONFLICT (day, station_id, fixture_id, slot) "
                  "DO UPDATE SET tested = tested + 1, passed = passed + excluded.passed");
    std::mt19937_64 rng(1);
    std::normal_distribution<double> angle(0, 0.5), scale(0, 2000);
    std::uniform_real_distribution<double> u01(0, 1);
    const double seconds_per_run = 365.0 * 86400 / double(runs);
    qint64 next_unit = 0;
    std::vector<qint64> previous_units(4, 0);
    const auto t0 = Clock::now();
    db.transaction();
    for (qint64 r = 1; r <= runs; ++r) {
        const QDateTime started = kYearStart.addMSecs(qint64(seconds_per_run * 1000 * double(r - 1)));
        const QString started_text = started.toString(Qt::ISODateWithMs);
        const QString station = QStringLiteral("st-%1").arg(1 + r % 10, 2, 10, QLatin1Char('0'));
        const QString fixture = QStringLiteral("fx-%1").arg(1 + r % 10, 2, 10, QLatin1Char('0'));
        const bool retest = r > 1 && u01(rng) < 0.05;  // 5 % of fixtures are retested
        run.bindValue(0, r);
        run.bindValue(1, QStringLiteral("bench-%1").arg(r));
        run.bindValue(2, station);
        run.bindValue(3, fixture);
        run.bindValue(4, started_text);
        exec(run, "insert run");
        bool any_fail = false;
        for (int slot = 0; slot < 4; ++slot) {
            const qint64 u = retest ? previous_units[slot] : next_unit++;
            previous_units[slot] = u;
            unit.bindValue(0, serialOf(u));
            unit.bindValue(1, started_text);
            exec(unit, "insert unit");
            ru.bindValue(0, r);
            ru.bindValue(1, slot);
            ru.bindValue(2, serialOf(u));
            exec(ru, "insert run unit");
            QVariantList v = {r, slot};
            for (int m = 0; m < 3; ++m)
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j)
                        v << (m == 2 ? 3.5e-5 : (i == j ? 1.0 : 0.0) + 1e-3 * angle(rng));
            v << 0.1 << -0.2 << 0.3;
            for (int k = 0; k < 6; ++k)
                v << angle(rng);
            for (int k = 0; k < 3; ++k)
                v << scale(rng);
            v << 0.004 << 50.0 << 0.3 << 6.0 << 3.6;
            for (int k = 0; k < v.size(); ++k)
                res.bindValue(k, v[k]);
            exec(res, "insert result");
            const bool pass = u01(rng) > 0.03;
            any_fail = any_fail || !pass;
            verdict.bindValue(0, pass ? "pass" : "fail");
            verdict.bindValue(1, r);
            verdict.bindValue(2, slot);
            exec(verdict, "verdict");
            yield.bindValue(0, started_text.left(10));
            yield.bindValue(1, station);
            yield.bindValue(2, fixture);
            yield.bindValue(3, slot);
            yield.bindValue(4, pass ? 1 : 0);
            exec(yield, "yield");
        }
        seal.bindValue(0, any_fail ? "failed" : "passed");
        seal.bindValue(1, started.addSecs(300).toString(Qt::ISODateWithMs));
        seal.bindValue(2, r);
        seal.bindValue(3, r);
        exec(seal, "seal");
        if (r % 20000 == 0) {
            db.commit();
            db.transaction();
            std::fprintf(stderr, "\r  generated %lld / %lld runs (%.0f s)", r, runs, ms(Clock::now() - t0) / 1000);
        }
    }
    db.commit();
    db.close();
    db = QSqlDatabase();
    QSqlDatabase::removeDatabase("gen");
    std::fprintf(stderr, "\n");
    std::printf("generated %lld runs (%lld units) in %.1f s\n", runs, next_unit, ms(Clock::now() - t0) / 1000);
}

qint64 countRuns(const QString &path)
{
    QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", "count");
    db.setDatabaseName(path);
    qint64 n = -1;
    if (db.open()) {
        QSqlQuery q(db);
        if (q.exec("SELECT COUNT(*) FROM runs") && q.next())
            n = q.value(0).toLongLong();
    }
    db.close();
    db = QSqlDatabase();
    QSqlDatabase::removeDatabase("count");
    return n;
}

}  // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QString path = QStringLiteral("/tmp/imualign-bench.sqlite");
    qint64 runs = 1000000;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--db"))
            path = QString::fromLocal8Bit(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--runs"))
            runs = std::atoll(argv[i + 1]);
        else {
            std::fprintf(stderr, "bench_db: unknown option %s\n", argv[i]);
            return 2;
        }
    }
    if (!QFileInfo::exists(path) || countRuns(path) < runs)
        generate(path, runs);
    const qint64 present = countRuns(path);
    std::printf("database %s: %lld runs, %.0f MB\n", qPrintable(path), present, QFileInfo(path).size() / 1e6);

    auto t = Clock::now();
    {
        SqliteOptions ro;
        ro.path = path;
        ro.read_only = true;
        SqliteStore reader(ro);
        std::printf("open for reading (CLI verbs): %.1f ms\n", ms(Clock::now() - t));
    }
    t = Clock::now();
    {
        SqliteStore first({path});
        std::printf("open for writing, %s: %.0f ms\n",
                    first.integrityScanned() ? "full integrity scan (no clean-close marker)" : "after a clean close (scan skipped)",
                    ms(Clock::now() - t));
    }
    t = Clock::now();
    SqliteStore store({path});
    std::printf("open for writing again, %s: %.1f ms\n",
                store.integrityScanned() ? "full integrity scan" : "after the clean close just made (scan skipped)",
                ms(Clock::now() - t));

    std::mt19937_64 rng(7);
    std::uniform_int_distribution<qint64> pick(0, present * 4 * 9 / 10);
    std::vector<double> history_ms, latest_ms;
    size_t rows = 0;
    for (int k = 0; k < 1000; ++k) {
        const QString serial = serialOf(pick(rng));
        t = Clock::now();
        rows += store.unitHistory(serial).size();
        history_ms.push_back(ms(Clock::now() - t));
        t = Clock::now();
        const auto a = store.latestPassingAlignment(serial);
        latest_ms.push_back(ms(Clock::now() - t));
        (void)a;
    }
    const Summary h = summarize(history_ms), l = summarize(latest_ms);
    std::printf("unit history (1000 random serials, %zu rows): median %.3f ms, p99 %.3f ms, max %.3f ms\n", rows, h.median,
                h.p99, h.max);
    std::printf("latest passing matrix:                      median %.3f ms, p99 %.3f ms, max %.3f ms\n", l.median, l.p99,
                l.max);

    StatsFilter year;
    year.since_utc = kYearStart;
    year.until_utc = kYearStart.addDays(365);
    std::vector<double> yield_ms;
    size_t days = 0;
    for (int k = 0; k < 20; ++k) {
        t = Clock::now();
        days = store.yield(year, YieldGroup::Day).size();
        yield_ms.push_back(ms(Clock::now() - t));
    }
    const Summary y = summarize(yield_ms);
    std::printf("daily yield over a year (%zu days): median %.2f ms, max %.2f ms\n", days, y.median, y.max);

    // The GUI's history: a page of 500 runs and the total, newest first, unfiltered and filtered.
    auto listing = [&](const char *what, const RunFilter &f) {
        std::vector<double> times;
        qint64 total = 0;
        for (int k = 0; k < 10; ++k) {
            t = Clock::now();
            total = store.listRuns(f, 500).total;
            times.push_back(ms(Clock::now() - t));
        }
        const Summary s = summarize(times);
        std::printf("history page of 500, %-34s (%lld match): median %.1f ms, max %.1f ms\n", what, total, s.median, s.max);
    };
    listing("all runs", RunFilter{});
    RunFilter by_serial;
    by_serial.serial_contains = serialOf(present / 3).left(8);  // a substring shared by a block of units
    listing("serial substring", by_serial);
    RunFilter failed;
    failed.unit_verdict = Verdict::Fail;
    listing("a failed unit", failed);
    RunFilter station_month;
    station_month.station_id = QStringLiteral("st-03");
    station_month.since_utc = kYearStart.addDays(100);
    station_month.until_utc = kYearStart.addDays(130);
    listing("one station, 30 days", station_month);

    // A run as the engine writes it: begin, 7 table steps (static + 3 axes x
    // +/-) with the 4 units' windows committed together per step, finish.
    auto writeRuns = [&](SqliteStore &target, const char *tag) {
        std::vector<double> times;
        for (int k = 0; k < 20; ++k) {
            RunHeader hdr;
            hdr.station_id = "st-01";
            hdr.fixture_id = "fx-01";
            hdr.fixture_slots = 4;
            hdr.operator_name = "bench";
            hdr.software_version = hdr.source_revision = hdr.profile_name = hdr.profile_version = "b";
            hdr.profile_sha256 = hdr.limits_version = hdr.station_config_sha256 = "b";
            for (int s = 0; s < 4; ++s)
                hdr.units.push_back({s, QStringLiteral("WR%1-%2-%3").arg(tag).arg(k).arg(s), {}, {}});
            RunOutcome out;
            for (int s = 0; s < 4; ++s) {
                UnitResult u;
                u.slot = s;
                u.verdict = Verdict::Pass;
                out.units.push_back(u);
            }
            t = Clock::now();
            const QString uuid = target.beginRun(hdr);
            for (int seq = 0; seq < 7; ++seq) {
                std::vector<StepRecord> table_step(4);
                for (int s = 0; s < 4; ++s) {
                    table_step[s].slot = s;
                    table_step[s].seq = seq;
                    table_step[s].unit_axis = "+x";
                }
                target.addSteps(uuid, table_step);
            }
            target.finishRun(uuid, out);
            times.push_back(ms(Clock::now() - t));
        }
        return summarize(times);
    };
    const Summary w = writeRuns(store, "full");
    std::printf("full run write, synchronous=FULL (begin, 7 table steps x 4 units, finish = 9 commits): median %.1f ms, "
                "max %.1f ms\n", w.median, w.max);
    SqliteOptions nosync;
    nosync.path = path;
    nosync.synchronous_full = false;
    SqliteStore unsynced(nosync);
    const Summary c = writeRuns(unsynced, "off");
    std::printf("the same with synchronous=OFF (the store's own cost, no fsync): median %.1f ms, max %.1f ms\n", c.median, c.max);
    std::printf("=> fsync share: %.1f ms for 9 commits (%.2f ms per commit on this disk)\n", w.median - c.median,
                (w.median - c.median) / 9);
    return 0;
}
