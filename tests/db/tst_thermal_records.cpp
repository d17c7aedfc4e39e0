// The records of a thermal run (issue 21; schema 5): written through the real
// run sink into an SQLite file on disk with the run's finish, read back
// exactly, immutable, covered by the chain hash; refused whole when a value
// cannot be stored; exported as JSON (read back), CSV (RFC 4180, formulas
// neutralised) and a C header whose evaluation function, compiled by the
// system C compiler, agrees with ThermalModel::evaluate; `db stats`'s
// distributions of the first-order coefficients.
#include "db_test_support.h"
#include "thermal_test_support.h"

#include "imualign/db/export_text.h"
#include "imualign/db/exports.h"
#include "imualign/db/run_sink.h"
#include "imualign/db/sqlite_store.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace imualign;
using namespace imualign::db;
using namespace imualign::db::test;

namespace {

const unsigned kSeed = 21;

// A thermal run as the engine reports it, written through StoreRunSink:
// windows tagged with their set point, every unit's analysis with its record.
QString writeThermalRun(SqliteStore &store, int index, unsigned seed, int no_model_slot = -1)
{
    RunHeader h = headerFor(index);
    StoreRunSink sink(store, h);
    RunSetup setup;
    setup.profile.name = "thermal";
    setup.profile.version = "1";
    setup.profile.sha256 = std::string(64, 'a');
    setup.profile.limits.version = "L1";
    // One step of two windows (+/-100 deg/s): the engine numbers the windows
    // 0 and 1 again at every set point, after that set point's static capture.
    ProfileStep step;
    step.rates_dps = {100};
    step.order = imualign::RateOrder::PlusMinus;
    setup.profile.steps = {step};
    for (const RunUnit &u : h.units)
        setup.units.push_back({u.slot, u.serial.toStdString(), Eigen::Matrix3d::Identity()});
    sink.begin(setup);
    const RunOutcome outcome = thermalOutcome(outcomeFor(index), seed, no_model_slot);
    for (int k = 0; k < 2 * int(kThermalSetPoints.size()); ++k) {
        std::vector<std::pair<int, WindowStats>> per_slot;
        for (const RunUnit &u : h.units) {
            WindowStats w;
            w.window = k % 2 - 1;  // the static capture, then window 0, at each set point
            w.thermal_step = k / 2;
            w.axis = "+z";
            w.commanded_rate_dps = 100;
            w.t_start_ns = std::int64_t(k + 1) * 1000000000;
            w.t_end_ns = w.t_start_ns + 500000000;
            w.samples = 100;
            w.sequence_span = 100;
            w.temperature_c = kThermalSetPoints[std::size_t(k / 2)];
            per_slot.push_back({u.slot, w});
        }
        sink.windowDone(per_slot);
    }
    RunReport report;
    report.status = imualign::RunStatus::Failed;
    report.thermal_steps = outcome.thermal_steps;
    for (const UnitResult &r : outcome.units) {
        UnitAnalysis a;
        a.slot = r.slot;
        a.pass = r.verdict == Verdict::Pass;
        if (!a.pass)
            a.reasons = {"residual misalignment 0.02 deg > 0.01 deg"};
        a.has_matrix = true;
        a.fit.M = r.M;
        a.fit.M_u = r.M_u;
        a.fit.bias_dps = r.bias_dps;
        a.alignment.A = r.M_inv;
        a.thermal = r.thermal;
        report.units.push_back(a);
        UnitRunData d;
        d.slot = r.slot;
        report.data.push_back(d);
    }
    sink.finish(report);
    return sink.runUuid();
}

void compareThermal(const UnitThermal &got, const UnitThermal &want)
{
    QCOMPARE(got.points.size(), want.points.size());
    for (std::size_t k = 0; k < want.points.size(); ++k) {
        const UnitThermalPoint &g = got.points[k], &w = want.points[k];
        QCOMPARE(g.step, w.step);
        QCOMPARE(g.held_out, w.held_out);
        QCOMPARE(g.has_estimate, w.has_estimate);
        QCOMPARE(g.problem, w.problem);
        QCOMPARE(g.point.temperature_c, w.point.temperature_c);
        QCOMPARE(g.chamber_c, w.chamber_c);
        QCOMPARE(g.sensor_flagged, w.sensor_flagged);
        if (w.has_estimate)
            for (int q = 0; q < kThermalQuantities; ++q) {
                QCOMPARE(thermalValue(g.point, q), thermalValue(w.point, q));
                QCOMPARE(thermalSigma(g.point, q), thermalSigma(w.point, q));
            }
    }
    QCOMPARE(got.model_problem, want.model_problem);
    QCOMPARE(bool(got.model), bool(want.model));
    QVERIFY(got.held_out_residual_deg == want.held_out_residual_deg);
    QVERIFY(got.held_out_residual_u_deg == want.held_out_residual_u_deg);
    if (!want.model)
        return;
    const ThermalModel &g = *got.model, &w = *want.model;
    QCOMPARE(g.order, w.order);
    QCOMPARE(g.t_ref_c, w.t_ref_c);
    QCOMPARE(g.t_scale_c, w.t_scale_c);
    QCOMPARE(g.t_min_c, w.t_min_c);
    QCOMPARE(g.t_max_c, w.t_max_c);
    for (int q = 0; q < kThermalQuantities; ++q) {
        QVERIFY(g.fits[std::size_t(q)].coef == w.fits[std::size_t(q)].coef);
        QVERIFY(g.fits[std::size_t(q)].cov == w.fits[std::size_t(q)].cov);
        QCOMPARE(g.fits[std::size_t(q)].chi2, w.fits[std::size_t(q)].chi2);
        QCOMPARE(g.fits[std::size_t(q)].dof, w.fits[std::size_t(q)].dof);
    }
    // Residuals are recomputed from the stored points and coefficients.
    QCOMPARE(g.residuals.size(), w.residuals.size());
    for (std::size_t i = 0; i < w.residuals.size(); ++i)
        for (int q = 0; q < kThermalQuantities; ++q)
            QVERIFY2(std::abs(g.residuals[i].normalized[std::size_t(q)] - w.residuals[i].normalized[std::size_t(q)]) < 1e-9,
                     qPrintable(QStringLiteral("residual %1 quantity %2").arg(i).arg(q)));
    QCOMPARE(bool(got.held_out), bool(want.held_out));
    QCOMPARE(got.held_out->temperature_c, want.held_out->temperature_c);
    QCOMPARE(got.held_out->extrapolated, want.held_out->extrapolated);
    QCOMPARE(got.held_out->max_abs_normalized, want.held_out->max_abs_normalized);
    QVERIFY(got.held_out->difference == want.held_out->difference);
    QVERIFY(got.held_out->sigma == want.held_out->sigma);
}

QString run(const QString &program, const QStringList &args, int *code)
{
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(program, args);
    if (!p.waitForFinished(60000))
        return QStringLiteral("(timed out)");
    *code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    return QString::fromUtf8(p.readAll());
}

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

}  // namespace

class TstThermalRecords : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;

private slots:
    void thermalRun_throughTheSink_readsBackExactly()
    {
        SqliteStore store({dir_.filePath("roundtrip.sqlite")});
        const QString uuid = writeThermalRun(store, 3, kSeed, /*no_model_slot=*/2);
        const RunOutcome want = thermalOutcome(outcomeFor(3), kSeed, 2);
        const auto d = store.runDetails(uuid);
        QVERIFY(d);
        QCOMPARE(d->thermal_steps.size(), want.thermal_steps.size());
        for (std::size_t k = 0; k < want.thermal_steps.size(); ++k) {
            const ThermalStepRecord &g = d->thermal_steps[k], &w = want.thermal_steps[k];
            QCOMPARE(g.index, w.index);
            QCOMPARE(g.set_point_c, w.set_point_c);
            QCOMPARE(g.held_out, w.held_out);
            QCOMPARE(g.soak_s, w.soak_s);
            QCOMPARE(g.chamber_c, w.chamber_c);
            QCOMPARE(g.measure_s, w.measure_s);
        }
        QCOMPARE(d->units.size(), want.units.size());
        for (std::size_t k = 0; k < want.units.size(); ++k) {
            QVERIFY(d->units[k].thermal);
            compareThermal(*d->units[k].thermal, *want.units[k].thermal);
            if (QTest::currentTestFailed())
                return;
        }
        QVERIFY(!d->units[2].thermal->model);
        // Each window keeps its set point, and the windows that repeat at every
        // set point get a seq of their own (before: the second set point's
        // static capture broke the (run, slot, seq) key and faulted the run).
        QCOMPARE(int(d->steps.size()), 2 * kUnitsPerRun * int(kThermalSetPoints.size()));
        for (const StepRecord &s : d->steps) {
            QVERIFY(s.thermal_step);
            QCOMPARE(s.seq / 3, *s.thermal_step);  // the plan's 2 windows and the static capture per set point
            QVERIFY(s.kind == (s.seq % 3 == 0 ? StepKind::Static : StepKind::Rotation));
        }
        const CheckReport c = store.check();
        QVERIFY2(c.ok(), qPrintable(c.problems.join("\n")));
        // A rate-only run beside it has no thermal record.
        const QString plain = store.beginRun(headerFor(4));
        store.finishRun(plain, outcomeFor(4));
        const auto p = store.runDetails(plain);
        QVERIFY(p->thermal_steps.empty());
        for (const UnitResult &u : p->units)
            QVERIFY(!u.thermal);
        QVERIFY(store.check().ok());
    }

    // Immutable like the rest, and in the chain hash: a coefficient edited
    // behind the store's back (its guard dropped first) breaks the chain.
    void thermalRows_immutableAndHashed()
    {
        const QString path = dir_.filePath("tamper.sqlite");
        SqliteStore store({path});
        writeThermalRun(store, 5, kSeed);
        QVERIFY(store.check().ok());
        RawConnection raw(path);
        for (const char *table : {"thermal_steps", "thermal_points", "thermal_models", "thermal_fits"}) {
            QString error;
            QVERIFY(!raw.exec(QStringLiteral("UPDATE %1 SET run_id = run_id").arg(table), &error));
            QVERIFY2(error.contains("immutable"), qPrintable(error));
            QVERIFY(!raw.exec(QStringLiteral("DELETE FROM %1").arg(table), &error));
            QVERIFY2(error.contains("never deleted"), qPrintable(error));
        }
        QString error;
        QVERIFY(!raw.exec("INSERT INTO thermal_steps SELECT run_id, 9, 0, 0, 0, 0, 0 FROM thermal_steps LIMIT 1", &error));
        QVERIFY2(error.contains("the run is finished"), qPrintable(error));
        QVERIFY(raw.exec("DROP TRIGGER thermal_fits_no_update"));
        QVERIFY(raw.exec("UPDATE thermal_fits SET coef_1 = coef_1 * 1.000001 WHERE slot = 1 AND quantity = 9"));
        const CheckReport bad = store.check();
        QVERIFY(!bad.ok());
        QCOMPARE(bad.chain_breaks, qint64(1));
        QVERIFY2(bad.problems.join(" ").contains("thermal_fits_no_update"), qPrintable(bad.problems.join("\n")));
    }

    // A record that cannot be stored as it is refuses the whole finish: the
    // run stays running, nothing of its outcome is written.
    void badThermalRecord_refusedWhole_nothingWritten_data()
    {
        QTest::addColumn<int>("fault");
        QTest::addColumn<QString>("message");
        QTest::newRow("nan coefficient") << 0 << "slot 2 model: bias_y_dps has a coefficient";
        QTest::newRow("unknown set point") << 1 << "slot 1 set point 7: the run has no such set point";
        QTest::newRow("order") << 2 << "slot 3 model: model order 4 is outside 0..3";
        QTest::newRow("coefficients") << 3 << "slot 1 model: m12 has 2 coefficients";
        QTest::newRow("held out without model") << 4 << "slot 4: a held-out check without a model";
    }
    void badThermalRecord_refusedWhole_nothingWritten()
    {
        QFETCH(int, fault);
        QFETCH(QString, message);
        SqliteStore store({dir_.filePath(QStringLiteral("bad%1.sqlite").arg(fault))});
        const QString uuid = store.beginRun(headerFor(6));
        RunOutcome o = thermalOutcome(outcomeFor(6), kSeed);
        if (fault == 0)
            o.units[1].thermal->model->fits[10].coef(1) = std::nan("");
        else if (fault == 1)
            o.units[0].thermal->points[2].step = 7;
        else if (fault == 2)
            o.units[2].thermal->model->order = 4;
        else if (fault == 3)
            o.units[0].thermal->model->fits[1].coef.resize(2);
        else
            o.units[3].thermal->model.reset();
        try {
            store.finishRun(uuid, o);
            QFAIL("finishRun accepted the record");
        } catch (const StoreError &e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains(message), e.what());
        }
        const auto d = store.runDetails(uuid);
        QVERIFY(d->status == db::RunStatus::Running);
        QVERIFY(d->thermal_steps.empty());
        for (const UnitResult &u : d->units)
            QVERIFY(!u.thermal && !u.has_matrix && u.verdict == Verdict::Pending);
    }

    // JSON carries the whole record; read back by a JSON parser it gives the
    // same coefficients and covariance, bit for bit.
    void jsonExport_readBack_sameCoefficients()
    {
        SqliteStore store({dir_.filePath("json.sqlite")});
        const QString uuid = writeThermalRun(store, 8, kSeed);
        const auto d = store.runDetails(uuid);
        const auto a = alignmentOf(*d, 1);
        QVERIFY(a && a->thermal && a->thermal->model);
        const QJsonObject o = QJsonDocument::fromJson(exportAlignment(*a, ExportFormat::Json)).object();
        const QJsonObject t = o["thermal"].toObject();
        const QJsonObject m = t["model"].toObject();
        const ThermalModel &want = *a->thermal->model;
        QCOMPARE(m["order"].toInt(), want.order);
        QCOMPARE(m["t_ref_c"].toDouble(), want.t_ref_c);
        QCOMPARE(m["t_scale_c"].toDouble(), want.t_scale_c);
        const QJsonArray qs = m["quantities"].toArray();
        QCOMPARE(qs.size(), kThermalQuantities);
        const QStringList names = {"m11", "m12", "m13", "m21", "m22", "m23", "m31", "m32", "m33", "bias_x_dps", "bias_y_dps", "bias_z_dps"};
        for (int q = 0; q < kThermalQuantities; ++q) {
            const QJsonObject qo = qs[q].toObject();
            QCOMPARE(qo["name"].toString(), names[q]);
            const QuantityFit &f = want.fits[std::size_t(q)];
            const QJsonArray coef = qo["coefficients"].toArray(), cov = qo["covariance"].toArray();
            QCOMPARE(coef.size(), want.order + 1);
            for (int j = 0; j <= want.order; ++j) {
                QCOMPARE(coef[j].toDouble(), f.coef(j));
                for (int k = 0; k <= want.order; ++k)
                    QCOMPARE(cov[j].toArray()[k].toDouble(), f.cov(j, k));
            }
            QCOMPARE(qo["dof"].toInt(), f.dof);
        }
        const QJsonArray points = t["points"].toArray();
        QCOMPARE(points.size(), int(kThermalSetPoints.size()));
        QCOMPARE(points[kHeldOutStep].toObject()["held_out"].toBool(), true);
        QCOMPARE(points[0].toObject()["M"].toArray()[0].toArray()[0].toDouble(), a->thermal->points[0].point.M(0, 0));
        QCOMPARE(t["held_out"].toObject()["temperature_c"].toDouble(), a->thermal->held_out->temperature_c);
        QCOMPARE(t["held_out_residual_deg"].toDouble(), *a->thermal->held_out_residual_deg);
        // The latest passing alignment (what `db export` reads) carries the same record.
        const auto latest = store.latestPassingAlignment(a->serial);
        QVERIFY(latest && latest->thermal && latest->thermal->model);
        QVERIFY(latest->thermal->model->fits[9].coef == want.fits[9].coef);
    }

    // CSV: the existing columns keep their places; the model's columns come
    // after them, read back exactly; a hostile serial stays one quoted,
    // neutralised cell.
    void csvExport_coefficientColumns_readBackExactly()
    {
        SqliteStore store({dir_.filePath("csv.sqlite")});
        const auto d = store.runDetails(writeThermalRun(store, 9, kSeed));
        auto a = alignmentOf(*d, 0);
        QVERIFY(a && a->thermal);
        a->serial = QStringLiteral("=HYPERLINK(\"x\",\"y\"),1");
        const QString csv = QString::fromUtf8(exportAlignment(*a, ExportFormat::Csv));
        const QStringList lines = csv.split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 2);
        const QString cell = QStringLiteral("\"'=HYPERLINK(\"\"x\"\",\"\"y\"\"),1\"");
        QCOMPARE(csvTextCell(a->serial), cell);
        QVERIFY2(lines[1].startsWith(cell + ","), qPrintable(lines[1].left(80)));
        const QStringList header = lines[0].split(',');
        const QStringList row = (QStringLiteral("serial") + lines[1].mid(cell.size())).split(',');
        QCOMPARE(row.size(), header.size());
        const int order_col = int(header.indexOf("thermal_order"));
        QVERIFY(order_col > header.indexOf("simulated"));
        const ThermalModel &m = *a->thermal->model;
        QCOMPARE(row[order_col].toInt(), m.order);
        QCOMPARE(row[header.indexOf("thermal_t_ref_c")].toDouble(), m.t_ref_c);
        for (int q = 0; q < kThermalQuantities; ++q)
            for (int j = 0; j <= m.order; ++j) {
                const QString name = (q < 9 ? QStringLiteral("m%1%2").arg(q / 3 + 1).arg(q % 3 + 1)
                                            : QStringLiteral("bias_%1_dps").arg(QChar("xyz"[q - 9]))) +
                                     QStringLiteral("_c%1").arg(j);
                const qsizetype col = header.indexOf(name);
                QVERIFY2(col >= 0, qPrintable(name));
                QCOMPARE(row[col].toDouble(), m.fits[std::size_t(q)].coef(j));
                QCOMPARE(row[col + 1].toDouble(), std::sqrt(m.fits[std::size_t(q)].cov(j, j)));
                QCOMPARE(header[col + 1], name + "_u");
            }
        QCOMPARE(row[header.indexOf("thermal_held_out_residual_deg")].toDouble(), *a->thermal->held_out_residual_deg);
    }

    // The C header's evaluation functions, compiled by the system C compiler
    // (-Wall -Wextra -Werror), give M(T), bias(T) and M(T)^-1 as
    // ThermalModel::evaluate does, to 1e-12 relative, at temperatures inside
    // and outside the fitted range; a hostile serial only changes the names.
    void cHeader_evaluationFunction_agreesWithThermalModel()
    {
        const QString cc = QStandardPaths::findExecutable("cc");
        if (cc.isEmpty())
            QSKIP("no C compiler (cc) on PATH to compile the exported header");
        SqliteStore store({dir_.filePath("cheader.sqlite")});
        const auto d = store.runDetails(writeThermalRun(store, 10, kSeed));
        auto a = alignmentOf(*d, 3);
        QVERIFY(a && a->thermal && a->thermal->model);
        a->serial = QStringLiteral("SN */ #define x (y) \\ 7");
        const QString id = cIdentifierPart(a->serial);
        QCOMPARE(id, QStringLiteral("SN_____DEFINE_X__Y____7"));
        QTemporaryDir dir;
        QFile h(dir.filePath("unit.h"));
        QVERIFY(h.open(QIODevice::WriteOnly));
        h.write(exportAlignment(*a, ExportFormat::CHeader));
        h.close();
        const std::vector<double> temps = {-45.0, -40.0, -12.5, 0.0, 25.0, 37.25, 55.0, 85.0, 90.0};
        QString probe = QStringLiteral("#include <stdio.h>\n#include \"unit.h\"\nint main(void) {\n"
                                       "    static const double t[] = {");
        for (double t : temps)
            probe += QString::number(t, 'g', 17) + ",";
        probe += QStringLiteral("};\n    unsigned k; int i, j;\n    for (k = 0; k < sizeof t / sizeof t[0]; ++k) {\n"
                                "        double m[3][3], minv[3][3], b[3], b2[3];\n"
                                "        const int r = imualign_%1_thermal_response(t[k], m, b);\n"
                                "        const int r2 = imualign_%1_thermal_alignment(t[k], minv, b2);\n"
                                "        printf(\"%d %d\", r, r2);\n"
                                "        for (i = 0; i < 3; ++i) for (j = 0; j < 3; ++j) printf(\" %.17g %.17g\", m[i][j], minv[i][j]);\n"
                                "        for (i = 0; i < 3; ++i) printf(\" %.17g %.17g\", b[i], b2[i]);\n"
                                "        printf(\"\\n\");\n    }\n    return 0;\n}\n")
                     .arg(id);
        QFile c(dir.filePath("probe.c"));
        QVERIFY(c.open(QIODevice::WriteOnly));
        c.write(probe.toUtf8());
        c.close();
        int code = -1;
        const QString exe = dir.filePath("probe");
        const QString build = run(cc, {"-std=c99", "-Wall", "-Wextra", "-Werror", "-Wno-unused-const-variable", "-o", exe, c.fileName()}, &code);
        QVERIFY2(code == 0, qPrintable(build));
        const QStringList out = run(exe, {}, &code).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(code, 0);
        QCOMPARE(out.size(), int(temps.size()));
        const ThermalModel &model = *a->thermal->model;
        for (std::size_t k = 0; k < temps.size(); ++k) {
            const QStringList v = out[int(k)].split(' ');
            QCOMPARE(v.size(), 2 + 18 + 6);
            const bool outside = temps[k] < model.t_min_c || temps[k] > model.t_max_c;
            QCOMPARE(v[0].toInt(), outside ? 1 : 0);
            QCOMPARE(v[1].toInt(), outside ? 1 : 0);
            const ThermalEvaluation e = model.evaluate(temps[k]);
            const Eigen::Matrix3d inv = e.M.inverse();
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) {
                    const double m = v[2 + 2 * (3 * i + j)].toDouble(), mi = v[3 + 2 * (3 * i + j)].toDouble();
                    QVERIFY2(rel(m, e.M(i, j)) < 1e-12, qPrintable(QStringLiteral("M%1%2 at %3: %4 vs %5").arg(i).arg(j).arg(temps[k]).arg(m, 0, 'g', 17).arg(e.M(i, j), 0, 'g', 17)));
                    QVERIFY2(rel(mi, inv(i, j)) < 1e-12, qPrintable(QStringLiteral("Minv%1%2 at %3").arg(i).arg(j).arg(temps[k])));
                }
            for (int i = 0; i < 3; ++i) {
                QVERIFY2(rel(v[20 + 2 * i].toDouble(), e.bias_dps(i)) < 1e-12, qPrintable(QStringLiteral("bias %1 at %2").arg(i).arg(temps[k])));
                QCOMPARE(v[21 + 2 * i].toDouble(), v[20 + 2 * i].toDouble());
            }
        }
    }

    // db stats: the 12 first-order coefficients over passing units with a
    // model, as computed here from the stored models.
    void stats_firstOrderCoefficients_overPassingUnitsWithAModel()
    {
        SqliteStore store({dir_.filePath("stats.sqlite")});
        std::vector<std::pair<UnitResult, UnitThermal>> passing;
        for (int index = 11; index < 14; ++index) {
            const QString uuid = writeThermalRun(store, index, kSeed + unsigned(index), /*no_model_slot=*/index == 12 ? 0 : -1);
            const auto d = store.runDetails(uuid);
            for (const UnitResult &u : d->units)
                if (u.verdict == Verdict::Pass && u.thermal && u.thermal->model)
                    passing.push_back({u, *u.thermal});
        }
        const std::vector<Distribution> dist = store.thermalDistributions({});
        QCOMPARE(int(dist.size()), 12);
        QVERIFY(passing.size() >= 6);
        auto check = [&](int k, const QString &name, int q, double factor) {
            QCOMPARE(dist[std::size_t(k)].quantity, name);
            double sum = 0, sum2 = 0, lo = 1e300, hi = -1e300;
            for (const auto &[u, t] : passing) {
                const double v = t.model->fits[std::size_t(q)].coef(1) / t.model->t_scale_c * factor;
                sum += v, sum2 += v * v, lo = std::min(lo, v), hi = std::max(hi, v);
            }
            const double n = double(passing.size()), mean = sum / n;
            QCOMPARE(dist[std::size_t(k)].count, qint64(passing.size()));
            QVERIFY2(std::abs(dist[std::size_t(k)].mean - mean) <= 1e-9 * std::abs(hi - lo), qPrintable(name));
            QVERIFY2(rel(dist[std::size_t(k)].std_dev, std::sqrt((sum2 - n * mean * mean) / (n - 1))) < 1e-6, qPrintable(name));
            QCOMPARE(dist[std::size_t(k)].min, lo);
            QCOMPARE(dist[std::size_t(k)].max, hi);
        };
        check(0, "bias_x_dps_per_c", 9, 1);
        check(2, "bias_z_dps_per_c", 11, 1);
        check(3, "scale_error_x_ppm_per_c", 0, 1e6);
        check(5, "scale_error_z_ppm_per_c", 8, 1e6);
        check(6, "phi_xy_deg_per_c", 1, 180 / M_PI);
        check(11, "phi_zy_deg_per_c", 7, 180 / M_PI);
        // Their truth spreads: 1e-3 deg/s/C, 50 ppm/C, 0.003 deg/C.
        QVERIFY(dist[0].max - dist[0].min > 1e-4 && std::abs(dist[0].max) < 1.3e-3);
        QVERIFY(std::abs(dist[3].max) < 60 && std::abs(dist[6].max) < 0.0035);
        // A period without thermal units: all 12, none counted.
        StatsFilter none;
        none.station_id = "no-such-station";
        for (const Distribution &d : store.stats(none).thermal_distributions)
            QCOMPARE(d.count, qint64(0));
    }
};

QTEST_GUILESS_MAIN(TstThermalRecords)
#include "tst_thermal_records.moc"
