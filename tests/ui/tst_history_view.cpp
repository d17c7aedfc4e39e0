// The history view (offscreen) over a real SQLite file holding real runs:
// the engine in simulated time records them through db::StoreRunSink
// (history_fixture.h). The table against a direct SQL count and order, each
// filter, the stored M^-1 as shown, the matrix export and the certificate PDF
// against the database, and the refusals: an unwritable path, a running run's
// certificate, a unit that did not pass, a database that vanished.
#include "history_fixture.h"

#include "imualign/ui/history_view.h"
#include "imualign/ui/main_window.h"
#include "imualign/ui/run_details_panel.h"
#include "imualign/ui/run_list_model.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QHeaderView>
#include <QScrollArea>
#include <QScrollBar>
#include <QSqlDatabase>
#include <QSettings>
#include <QSqlQuery>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimeZone>

using namespace imualign;
using imualign::test::RunSpec;
using imualign::ui::HistoryView;
using imualign::ui::HistoryViewOptions;
using imualign::ui::RunDetailsPanel;
using imualign::ui::RunListModel;

namespace {

QDateTime utc(int y, int m, int d, int h) { return QDateTime(QDate(y, m, d), QTime(h, 0), QTimeZone::utc()); }

// The PDF's text (pdftotext -layout), or a null string when it cannot be run.
QString pdfText(const QString &pdf)
{
    QProcess p;
    p.start(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")});
    if (!p.waitForFinished(60000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
        return {};
    return QString::fromUtf8(p.readAllStandardOutput());
}

// A direct connection, beside the store: the test's independent view of the file.
class Sql {
public:
    explicit Sql(const QString &path) : name_(QStringLiteral("tst-history-%1").arg(++counter_))
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name_);
        db.setDatabaseName(path);
        db.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY"));
        db.open();
    }
    ~Sql() { QSqlDatabase::removeDatabase(name_); }
    QVariant value(const QString &sql, const QVariantList &args = {}) const
    {
        const QStringList rows = column(sql, args);
        return rows.isEmpty() ? QVariant() : QVariant(rows.front());
    }
    QStringList column(const QString &sql, const QVariantList &args = {}) const
    {
        QSqlQuery q(QSqlDatabase::database(name_));
        q.prepare(sql);
        for (const QVariant &a : args)
            q.addBindValue(a);
        QStringList out;
        if (!q.exec())
            return {QStringLiteral("SQL error")};
        while (q.next())
            out << q.value(0).toString();
        return out;
    }
    double real(const QString &sql, const QVariantList &args) const
    {
        QSqlQuery q(QSqlDatabase::database(name_));
        q.prepare(sql);
        for (const QVariant &a : args)
            q.addBindValue(a);
        if (!q.exec() || !q.next())
            return qQNaN();
        return q.value(0).toDouble();
    }

private:
    QString name_;
    static inline int counter_ = 0;
};

// The table's query runs on a worker thread: wait for its answer.
bool settled(HistoryView &v)
{
    return QTest::qWaitFor([&] { return !v.loading(); }, 10000);
}

QStringList uuidsShown(const HistoryView &v)
{
    QStringList out;
    for (const db::RunSummary &r : v.runModel()->runs())
        out << r.run_uuid;
    return out;
}

}  // namespace

class TstHistoryView : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString db_;
    // The runs by name: A, B (one unit out of spec), C (retest of A's unit on
    // another station), D (aborted), E (still running).
    QHash<QString, QString> uuid_;

    QString path(const QString &name) const { return tmp_.filePath(name); }
    std::unique_ptr<HistoryView> view(int page_size = 500) const
    {
        HistoryViewOptions o;
        o.db_path = db_;
        o.page_size = page_size;
        auto v = std::make_unique<HistoryView>(o);
        v->resize(1280, 800);
        v->show();
        if (!settled(*v))
            qWarning("the history's first query did not answer within 10 s");
        return v;
    }
    QStringList runs(std::initializer_list<const char *> names) const
    {
        QStringList out;
        for (const char *n : names)
            out << uuid_.value(QString::fromLatin1(n));
        return out;
    }

private slots:
    void initTestCase()
    {
        QVERIFY(tmp_.isValid());
        db_ = path(QStringLiteral("results.sqlite"));
        RunSpec a;
        a.started_utc = utc(2026, 11, 2, 9);
        a.serials = {QStringLiteral("SN-A001"), QStringLiteral("SN-A002")};
        a.seed = 11;
        a.simulated = false;  // as a real station records it: no seed
        uuid_[QStringLiteral("A")] = test::addRun(db_, a);
        RunSpec b;
        b.started_utc = utc(2026, 11, 15, 14);
        b.serials = {QStringLiteral("SN-B001"), QStringLiteral("SN-B002"), QStringLiteral("SN-B003")};
        b.seed = 12;
        b.misalign_slot = 1;
        b.operator_name = QStringLiteral("m.okafor");
        uuid_[QStringLiteral("B")] = test::addRun(db_, b);
        RunSpec c;
        c.station = QStringLiteral("line1-st02");
        c.fixture = QStringLiteral("fx-4b");
        c.started_utc = utc(2026, 12, 1, 8);
        c.serials = {QStringLiteral("SN-A001"), QStringLiteral("SN-C002")};
        c.seed = 13;
        uuid_[QStringLiteral("C")] = test::addRun(db_, c);
        RunSpec d;
        d.station = QStringLiteral("line1-st02");
        d.fixture = QStringLiteral("fx-4b");
        d.started_utc = utc(2026, 12, 5, 16);
        d.serials = {QStringLiteral("SN-D001"), QStringLiteral("SN-D002")};
        d.seed = 14;
        d.abort_at_window = 2;
        uuid_[QStringLiteral("D")] = test::addRun(db_, d);
        RunSpec e;
        e.started_utc = utc(2026, 12, 10, 10);
        e.serials = {QStringLiteral("SN-E001")};
        e.finish = false;
        uuid_[QStringLiteral("E")] = test::addRun(db_, e);

        // The fixture did what the scenarios need.
        const Sql sql(db_);
        QCOMPARE(sql.value(QStringLiteral("SELECT status FROM runs WHERE uuid = ?"), {uuid_["A"]}).toString(), QStringLiteral("passed"));
        QCOMPARE(sql.value(QStringLiteral("SELECT status FROM runs WHERE uuid = ?"), {uuid_["B"]}).toString(), QStringLiteral("failed"));
        QCOMPARE(sql.value(QStringLiteral("SELECT verdict FROM run_units WHERE serial = 'SN-B002'")).toString(), QStringLiteral("fail"));
        QCOMPARE(sql.value(QStringLiteral("SELECT status FROM runs WHERE uuid = ?"), {uuid_["C"]}).toString(), QStringLiteral("passed"));
        QCOMPARE(sql.value(QStringLiteral("SELECT status FROM runs WHERE uuid = ?"), {uuid_["D"]}).toString(), QStringLiteral("aborted"));
        QCOMPARE(sql.value(QStringLiteral("SELECT status FROM runs WHERE uuid = ?"), {uuid_["E"]}).toString(), QStringLiteral("running"));
    }

    void table_listsExactlyTheRunsNewestFirst()
    {
        const auto v = view();
        const Sql sql(db_);
        const QStringList want = sql.column(QStringLiteral("SELECT uuid FROM runs ORDER BY started_utc DESC"));
        QCOMPARE(qint64(want.size()), sql.value(QStringLiteral("SELECT COUNT(*) FROM runs")).toLongLong());
        QCOMPARE(v->runModel()->rowCount(), int(want.size()));
        QCOMPARE(v->totalRuns(), qint64(want.size()));
        QCOMPARE(uuidsShown(*v), want);
        QCOMPARE(uuidsShown(*v), runs({"E", "D", "C", "B", "A"}));
        QVERIFY(v->message().isEmpty());
        // What a row says: start, short uuid, station, units, verdict counts, status.
        const QAbstractItemModel *m = v->runModel();
        const int row = v->runModel()->rowOf(uuid_["B"]);
        QCOMPARE(m->index(row, RunListModel::Started).data().toString(), QStringLiteral("2026-11-15 14:00"));
        QCOMPARE(m->index(row, RunListModel::Run).data().toString(), uuid_["B"].left(8));
        QCOMPARE(m->index(row, RunListModel::Station).data().toString(), QStringLiteral("line1-st01"));
        QCOMPARE(m->index(row, RunListModel::Operator).data().toString(), QStringLiteral("m.okafor"));
        QCOMPARE(m->index(row, RunListModel::Units).data().toInt(), 3);
        QCOMPARE(m->index(row, RunListModel::Units).data(Qt::ToolTipRole).toString(), QStringLiteral("SN-B001, SN-B002, SN-B003"));
        QCOMPARE(m->index(row, RunListModel::Verdicts).data().toString(), QStringLiteral("2 pass · 1 fail"));
        QCOMPARE(m->index(row, RunListModel::Status).data().toString(), QStringLiteral("failed · sim"));
        QVERIFY(m->index(row, RunListModel::Status).data(Qt::ToolTipRole).toString().contains(QStringLiteral("Simulated station (seed 12)")));
        const int real = v->runModel()->rowOf(uuid_["A"]);
        QCOMPARE(m->index(real, RunListModel::Status).data().toString(), QStringLiteral("passed"));
        QVERIFY(m->index(real, RunListModel::Status).data(Qt::ToolTipRole).isNull());
        QCOMPARE(v->findChild<QLabel *>(QStringLiteral("showing"))->text(), QStringLiteral("5 run(s)"));
    }

    void filters_narrowToTheRightRuns_data()
    {
        QTest::addColumn<QString>("serial");
        QTest::addColumn<QString>("verdict");
        QTest::addColumn<QString>("station");
        QTest::addColumn<QDate>("from");
        QTest::addColumn<QDate>("to");
        QTest::addColumn<QString>("want");  // run names, newest first
        const QDate none;
        QTest::newRow("serial substring") << "A001" << "" << "" << none << none << "CA";
        QTest::newRow("serial, case-insensitive") << "sn-b00" << "" << "" << none << none << "B";
        QTest::newRow("serial matches nothing") << "ZZZ" << "" << "" << none << none << "";
        QTest::newRow("serial with a wildcard is literal") << "SN_A" << "" << "" << none << none << "";
        QTest::newRow("verdict pass") << "" << "pass" << "" << none << none << "CBA";
        QTest::newRow("verdict fail") << "" << "fail" << "" << none << none << "B";
        QTest::newRow("verdict error") << "" << "error" << "" << none << none << "D";
        QTest::newRow("aborted") << "" << "aborted" << "" << none << none << "D";
        QTest::newRow("serial and verdict: the same unit") << "SN-B002" << "pass" << "" << none << none << "";
        QTest::newRow("serial and verdict fail") << "SN-B002" << "fail" << "" << none << none << "B";
        QTest::newRow("station") << "" << "" << "line1-st02" << none << none << "DC";
        QTest::newRow("dates, both days included") << "" << "" << "" << QDate(2026, 11, 15) << QDate(2026, 12, 1) << "CB";
        QTest::newRow("one day") << "" << "" << "" << QDate(2026, 12, 5) << QDate(2026, 12, 5) << "D";
        QTest::newRow("station and dates") << "" << "" << "line1-st01" << QDate(2026, 11, 10) << QDate(2026, 12, 31) << "EB";
    }
    void filters_narrowToTheRightRuns()
    {
        QFETCH(QString, serial);
        QFETCH(QString, verdict);
        QFETCH(QString, station);
        QFETCH(QDate, from);
        QFETCH(QDate, to);
        QFETCH(QString, want);
        const auto v = view();
        QCOMPARE(v->runModel()->rowCount(), 5);
        auto *serial_edit = v->findChild<QLineEdit *>(QStringLiteral("serialFilter"));
        auto *verdict_box = v->findChild<QComboBox *>(QStringLiteral("verdictFilter"));
        auto *station_box = v->findChild<QComboBox *>(QStringLiteral("stationFilter"));
        auto *dates = v->findChild<QCheckBox *>(QStringLiteral("dateFilter"));
        QVERIFY(serial_edit && verdict_box && station_box && dates);
        QCOMPARE(station_box->count(), 3);  // all, and the two stations of the database
        QTest::keyClicks(serial_edit, serial);
        if (!verdict.isEmpty())
            verdict_box->setCurrentIndex(verdict_box->findData(verdict));
        if (!station.isEmpty()) {
            QVERIFY(station_box->findData(station) > 0);
            station_box->setCurrentIndex(station_box->findData(station));
        }
        if (from.isValid()) {
            dates->setChecked(true);
            v->findChild<QDateEdit *>(QStringLiteral("fromDate"))->setDate(from);
            v->findChild<QDateEdit *>(QStringLiteral("toDate"))->setDate(to);
        }
        QStringList expected;
        for (const QChar c : want)
            expected << uuid_.value(QString(c));
        // The filters apply when the typing pauses (a single-shot timer).
        QTRY_COMPARE_WITH_TIMEOUT(uuidsShown(*v), expected, 5000);
        QCOMPARE(v->totalRuns(), qint64(expected.size()));
        QVERIFY(v->message().isEmpty());
    }

    void selectingARun_showsTheStoredMatrices()
    {
        const auto v = view();
        QVERIFY(v->selectRun(uuid_["B"]));
        QCOMPARE(v->selectedRun(), uuid_["B"]);
        QVERIFY(v->selectUnit(1));
        const Sql sql(db_);
        const auto *minv = v->findChild<QTableWidget *>(QStringLiteral("matrixMinv"));
        const auto *m = v->findChild<QTableWidget *>(QStringLiteral("matrixM"));
        QVERIFY(minv && m && minv->isVisible());
        for (int i = 1; i <= 3; ++i)
            for (int j = 1; j <= 3; ++j) {
                const QVariantList key{uuid_["B"], 1};
                const QString from = QStringLiteral(" FROM results r JOIN runs ON runs.id = r.run_id WHERE runs.uuid = ? AND r.slot = ?");
                const double stored = sql.real(QStringLiteral("SELECT minv%1%2").arg(i).arg(j) + from, key);
                QVERIFY(!qIsNaN(stored));
                QCOMPARE(minv->item(i - 1, j - 1)->text(), RunDetailsPanel::matrixText(stored));
                const double mij = sql.real(QStringLiteral("SELECT m%1%2").arg(i).arg(j) + from, key);
                const double uij = sql.real(QStringLiteral("SELECT m_u%1%2").arg(i).arg(j) + from, key);
                QCOMPARE(m->item(i - 1, j - 1)->text(),
                         RunDetailsPanel::matrixText(mij) + QStringLiteral("\n±") + RunDetailsPanel::matrixText(uij));
            }
        // Out of spec: FAIL with the stored reason; the limits come from the run's manifest.
        const QString reason = sql.value(QStringLiteral("SELECT failure_reason FROM run_units WHERE serial = 'SN-B002'")).toString();
        QVERIFY(!reason.isEmpty());
        QCOMPARE(v->findChild<QLabel *>(QStringLiteral("verdictBadge"))->text(), QStringLiteral("FAIL"));
        QCOMPARE(v->findChild<QLabel *>(QStringLiteral("unitReason"))->text(), reason);
        const auto *ver = v->findChild<QTableWidget *>(QStringLiteral("verification"));
        QVERIFY(ver->rowCount() > 0);
        QCOMPARE(ver->item(0, 3)->text(), QStringLiteral("0.0400"));  // the short profile's max_residual_misalignment_deg
        // The steps: one row per table window of the run.
        const auto *steps = v->findChild<QTableWidget *>(QStringLiteral("steps"));
        QCOMPARE(qint64(steps->rowCount()),
                 sql.value(QStringLiteral("SELECT COUNT(DISTINCT seq) FROM steps s JOIN runs ON runs.id = s.run_id WHERE runs.uuid = ?"),
                           {uuid_["B"]}).toLongLong());
        QCOMPARE(steps->item(0, 1)->text(), QStringLiteral("Static capture"));
        QCOMPARE(steps->item(0, 0)->text(), QStringLiteral("1"));  // steps count from 1 for a person (seq 0 in the data)
        // The operator view's step names (ui/step_text.h), not a vocabulary of its own.
        QVERIFY2(steps->item(1, 1)->text().startsWith(QStringLiteral("Calibrate about +")), qPrintable(steps->item(1, 1)->text()));
        QVERIFY2(steps->item(steps->rowCount() - 1, 1)->text().startsWith(QStringLiteral("Verify about +")),
                 qPrintable(steps->item(steps->rowCount() - 1, 1)->text()));
        QCOMPARE(steps->item(0, 2)->text(), QStringLiteral("done"));
    }

    // Filtered by a serial, a run opens on that unit (not slot 1) and the
    // Verdicts column gives that unit's verdict, not the run's tally.
    void serialFilter_opensThatUnitAndShowsItsVerdict()
    {
        const auto v = view();
        QTest::keyClicks(v->findChild<QLineEdit *>(QStringLiteral("serialFilter")), QStringLiteral("sn-b002"));
        QTRY_COMPARE_WITH_TIMEOUT(uuidsShown(*v), runs({"B"}), 5000);
        const QAbstractItemModel *m = v->runModel();
        QCOMPARE(m->index(0, RunListModel::Verdicts).data().toString(), QStringLiteral("SN-B002: FAIL"));
        QCOMPARE(m->index(0, RunListModel::Verdicts).data(Qt::ForegroundRole).value<QColor>(), imualign::ui::verdictColor(db::Verdict::Fail));
        QVERIFY(v->selectRun(uuid_["B"]));
        QCOMPARE(v->selectedSlot(), 1);
        QCOMPARE(v->findChild<QLabel *>(QStringLiteral("unitTitle"))->text(), QStringLiteral("SN-B002  ·  slot 2"));
        QCOMPARE(v->findChild<QLabel *>(QStringLiteral("verdictBadge"))->text(), QStringLiteral("FAIL"));
        // A passing unit of the same run by its serial: its own PASS.
        auto *serial = v->findChild<QLineEdit *>(QStringLiteral("serialFilter"));
        serial->clear();
        QTest::keyClicks(serial, QStringLiteral("SN-B003"));
        QTRY_COMPARE_WITH_TIMEOUT(m->index(0, RunListModel::Verdicts).data().toString(), QStringLiteral("SN-B003: PASS"), 5000);
    }

    // Another unit's chip: the unit page scrolls back to its verdict; the
    // grids' headers are never cut; a simulated run says so in the details.
    void switchingUnits_scrollsToTheVerdict_headersWhole()
    {
        const auto v = view();
        v->resize(1440, 640);  // the 1440 px wide, short enough that the unit page scrolls
        QVERIFY(v->selectRun(uuid_["B"]));
        QVERIFY(v->selectUnit(0));
        auto *scroll = v->findChild<QLabel *>(QStringLiteral("verdictBadge"))->parentWidget()->parentWidget()->parentWidget();
        auto *area = qobject_cast<QScrollArea *>(scroll);
        QVERIFY(area);
        QTRY_VERIFY(area->verticalScrollBar()->maximum() > 0);
        area->verticalScrollBar()->setValue(area->verticalScrollBar()->maximum());
        QList<QPushButton *> chips = v->findChildren<QPushButton *>(QStringLiteral("unitChip"));
        QCOMPARE(chips.size(), 3);
        QTest::mouseClick(chips[1], Qt::LeftButton);
        QCOMPARE(v->selectedSlot(), 1);
        QCOMPARE(area->verticalScrollBar()->value(), 0);
        QCOMPARE(area->horizontalScrollBar()->maximum(), 0);  // whole headers, and still no sideways scrolling
        const QLabel *badge = v->findChild<QLabel *>(QStringLiteral("verdictBadge"));
        const QRect at(badge->mapTo(area->viewport(), QPoint(0, 0)), badge->size());
        QVERIFY2(area->viewport()->rect().contains(at), qPrintable(QStringLiteral("badge at %1,%2 %3x%4 in a viewport of %5x%6, scroll %7").arg(at.x()).arg(at.y()).arg(at.width()).arg(at.height()).arg(area->viewport()->width()).arg(area->viewport()->height()).arg(area->verticalScrollBar()->value())));
        for (const char *name : {"matrixM", "matrixMinv", "angles", "verification"}) {
            const auto *t = v->findChild<QTableWidget *>(QLatin1String(name));
            QVERIFY(t);
            for (int c = 0; c < t->columnCount(); ++c)
                QVERIFY2(t->horizontalHeader()->sectionSize(c) >= t->horizontalHeader()->sectionSizeHint(c),
                         qPrintable(QStringLiteral("%1 column '%2': %3 px of %4").arg(QLatin1String(name), t->horizontalHeaderItem(c)->text())
                                        .arg(t->horizontalHeader()->sectionSize(c)).arg(t->horizontalHeader()->sectionSizeHint(c))));
        }
        auto *simulated = v->findChild<QLabel *>(QStringLiteral("simulatedRun"));
        QVERIFY(simulated->isVisible());
        QVERIFY(simulated->text().contains(QStringLiteral("SIMULATED STATION (seed 12)")));
        QVERIFY(v->selectRun(uuid_["A"]));
        QVERIFY(!simulated->isVisible());
    }

    // Export matrix is disabled for a unit that did not pass, with the
    // reason as its tooltip, before any file dialog; enabled for a passing one.
    void exportButton_disabledForAFailedUnitWithTheReason()
    {
        const auto v = view();
        auto *button = v->findChild<QPushButton *>(QStringLiteral("exportMatrix"));
        QVERIFY(v->selectRun(uuid_["B"]));
        QVERIFY(v->selectUnit(1));
        QVERIFY(!button->isEnabled());
        const Sql sql(db_);
        const QString reason = sql.value(QStringLiteral("SELECT failure_reason FROM run_units WHERE serial = 'SN-B002'")).toString();
        QVERIFY2(button->toolTip().contains(QStringLiteral("SN-B002 did not pass (FAIL)")) && button->toolTip().contains(reason),
                 qPrintable(button->toolTip()));
        QVERIFY(v->selectUnit(0));
        QVERIFY(button->isEnabled());
        QVERIFY(!button->toolTip().contains(QStringLiteral("did not pass")));
    }

    void exportUnit_writesTheStoredMatrix()
    {
        const auto v = view();
        QVERIFY(v->selectRun(uuid_["A"]));
        const QString out = path(QStringLiteral("SN-A002.json"));
        QVERIFY2(v->exportUnit(1, out, db::ExportFormat::Json), qPrintable(v->message()));
        QVERIFY(!v->messageIsError());
        QVERIFY(v->message().contains(out));
        QFile f(out);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(o.value(QStringLiteral("serial")).toString(), QStringLiteral("SN-A002"));
        QCOMPARE(o.value(QStringLiteral("run_uuid")).toString(), uuid_["A"]);
        const QJsonArray minv = o.value(QStringLiteral("Minv")).toArray();
        QCOMPARE(minv.size(), 3);
        const Sql sql(db_);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                const double stored = sql.real(QStringLiteral("SELECT minv%1%2 FROM results r JOIN runs ON runs.id = r.run_id "
                                                              "WHERE runs.uuid = ? AND r.slot = 1").arg(i + 1).arg(j + 1),
                                               {uuid_["A"]});
                QCOMPARE(minv.at(i).toArray().at(j).toDouble(), stored);  // exact: 17 digits
            }
        // The firmware header of the same unit, as `db export --format c-header`.
        const QString header = path(QStringLiteral("sn_a002.h"));
        QVERIFY(v->exportUnit(1, header, db::ExportFormat::CHeader));
        QFile h(header);
        QVERIFY(h.open(QIODevice::ReadOnly));
        QVERIFY(h.readAll().contains("IMUALIGN_SN_A002_MINV[3][3]"));
    }

    void export_ofAUnitThatDidNotPass_isRefused()
    {
        const auto v = view();
        QVERIFY(v->selectRun(uuid_["B"]));
        const QString out = path(QStringLiteral("SN-B002.json"));
        QVERIFY(!v->exportUnit(1, out, db::ExportFormat::Json));
        QVERIFY(v->messageIsError());
        QVERIFY2(v->message().contains(QStringLiteral("SN-B002 did not pass")), qPrintable(v->message()));
        QVERIFY(!QFile::exists(out));
    }

    void certificate_isWrittenWithSerialAndVerdict()
    {
        const auto v = view();
        QVERIFY(v->selectRun(uuid_["B"]));
        const QString pass = path(QStringLiteral("SN-B001.pdf"));
        QVERIFY2(v->writeCertificate(0, pass), qPrintable(v->message()));
        QVERIFY(!v->messageIsError());
        const QString fail = path(QStringLiteral("SN-B002.pdf"));
        QVERIFY2(v->writeCertificate(1, fail), qPrintable(v->message()));
        const QString text_pass = pdfText(pass);
        const QString text_fail = pdfText(fail);
        if (text_pass.isNull())
            QFAIL("pdftotext (poppler-utils) is needed to read the certificate back");
        QVERIFY(text_pass.contains(QStringLiteral("SN-B001")));
        QVERIFY(text_pass.contains(QStringLiteral("PASS")));
        QVERIFY(!text_pass.contains(QStringLiteral("SN-B002")));
        QVERIFY(text_fail.contains(QStringLiteral("SN-B002")));
        QVERIFY(text_fail.contains(QStringLiteral("FAIL")));
        QVERIFY(text_fail.contains(uuid_["B"]));
        // The run report of the same run.
        const QString report = path(QStringLiteral("run-B.pdf"));
        QVERIFY2(v->writeRunReport(report), qPrintable(v->message()));
        const QString text_run = pdfText(report);
        for (const char *s : {"SN-B001", "SN-B002", "SN-B003"})
            QVERIFY2(text_run.contains(QString::fromLatin1(s)), s);
    }

    void unwritablePath_showsTheErrorAndWritesNothing()
    {
        const auto v = view();
        QVERIFY(v->selectRun(uuid_["A"]));
        const QString pdf = path(QStringLiteral("no-such-dir/SN-A001.pdf"));
        QVERIFY(!v->writeCertificate(0, pdf));
        QVERIFY(v->messageIsError());
        QVERIFY2(v->message().contains(QStringLiteral("cannot write '%1'").arg(pdf)), qPrintable(v->message()));
        QVERIFY(!QFile::exists(pdf));
        const QString json = path(QStringLiteral("no-such-dir/SN-A001.json"));
        QVERIFY(!v->exportUnit(0, json, db::ExportFormat::Json));
        QVERIFY(v->message().contains(QStringLiteral("cannot write '%1'").arg(json)));
        QVERIFY(!QFile::exists(json));
        QVERIFY(!v->writeRunReport(path(QStringLiteral("no-such-dir/run.pdf"))));
        QVERIFY(!QDir(path(QStringLiteral("no-such-dir"))).exists());
        // The banner is a widget in the view, visible, not a dialog.
        QVERIFY(v->findChild<QFrame *>(QStringLiteral("banner"))->isVisible());
    }

    void runningRun_certificateRefusedAsTheCliDoes()
    {
        const auto v = view();
        QVERIFY(v->selectRun(uuid_["E"]));
        const QString pdf = path(QStringLiteral("SN-E001.pdf"));
        QVERIFY(!v->writeCertificate(0, pdf));
        QVERIFY(v->messageIsError());
        QVERIFY2(v->message().contains(QStringLiteral("run %1 is still running: it has no outcome to certify").arg(uuid_["E"])),
                 qPrintable(v->message()));
        QVERIFY(!QFile::exists(pdf));
        // A running run can be reported, as `report run` does.
        const QString report = path(QStringLiteral("run-E.pdf"));
        QVERIFY2(v->writeRunReport(report), qPrintable(v->message()));
        QVERIFY(pdfText(report).contains(QStringLiteral("RUNNING")));
    }

    void abortedRun_unitIsCertifiedAsErrorWithoutAMatrix()
    {
        // `imualign report unit` certifies an aborted run's unit as ERROR
        // (no matrix, no plot); the view does the same and exports nothing.
        const auto v = view();
        QVERIFY(v->selectRun(uuid_["D"]));
        QCOMPARE(v->findChild<QLabel *>(QStringLiteral("verdictBadge"))->text(), QStringLiteral("ERROR"));
        QVERIFY(!v->findChild<QTableWidget *>(QStringLiteral("matrixMinv"))->isVisible());
        const QString pdf = path(QStringLiteral("SN-D001.pdf"));
        QVERIFY2(v->writeCertificate(0, pdf), qPrintable(v->message()));
        const QString text = pdfText(pdf);
        QVERIFY(text.contains(QStringLiteral("SN-D001")));
        QVERIFY(text.contains(QStringLiteral("ERROR")));
        const QString json = path(QStringLiteral("SN-D001.json"));
        QVERIFY(!v->exportUnit(0, json, db::ExportFormat::Json));
        QVERIFY(v->messageIsError());
        QVERIFY(!QFile::exists(json));
    }

    void refresh_showsANewRunAndKeepsTheSelection()
    {
        const QString copy = path(QStringLiteral("copy.sqlite"));
        QVERIFY(QFile::copy(db_, copy));
        HistoryViewOptions o;
        o.db_path = copy;
        HistoryView v(o);
        v.show();
        QVERIFY(settled(v));
        QCOMPARE(v.runModel()->rowCount(), 5);
        QVERIFY(v.selectRun(uuid_["C"]));
        QVERIFY(v.selectUnit(1));
        RunSpec f;
        f.started_utc = utc(2026, 12, 12, 9);
        f.serials = {QStringLiteral("SN-F001")};
        f.seed = 15;
        const QString added = test::addRun(copy, f);
        QCOMPARE(v.runModel()->rowCount(), 5);  // until refreshed
        QTest::mouseClick(v.findChild<QPushButton *>(QStringLiteral("refresh")), Qt::LeftButton);
        QVERIFY(v.loading());
        QTRY_COMPARE_WITH_TIMEOUT(v.runModel()->rowCount(), 6, 10000);
        QCOMPARE(uuidsShown(v).front(), added);
        QCOMPARE(v.selectedRun(), uuid_["C"]);
        QCOMPARE(v.selectedSlot(), 1);
    }

    void mainWindow_historyTabRefreshesWhenARunFinishes()
    {
        const QString copy = path(QStringLiteral("window.sqlite"));
        QVERIFY(QFile::copy(db_, copy));
        ui::OperatorViewOptions o;
        o.db_path = copy;
        ui::MainWindow w(o);
        auto *history = w.findChild<HistoryView *>();
        QVERIFY(history);
        QCOMPARE(w.tabs()->tabText(w.tabs()->indexOf(history)), QStringLiteral("History"));
        QCOMPARE(history->databasePath(), copy);
        QVERIFY(settled(*history));
        QCOMPARE(history->runModel()->rowCount(), 5);
        RunSpec g;
        g.started_utc = utc(2026, 12, 12, 15);
        g.serials = {QStringLiteral("SN-G001")};
        g.seed = 16;
        test::addRun(copy, g);
        emit w.operatorView()->runFinished(ui::RunOutcome{});  // as the operator view does at the end of a run
        QTRY_COMPARE_WITH_TIMEOUT(history->runModel()->rowCount(), 6, 10000);
        QSettings().clear();
    }

    void paging_showsAPageAndTheTotal()
    {
        const auto v = view(2);
        QCOMPARE(v->runModel()->rowCount(), 2);
        QCOMPARE(v->totalRuns(), qint64(5));
        QCOMPARE(v->findChild<QLabel *>(QStringLiteral("showing"))->text(), QStringLiteral("Showing 2 of 5 runs"));
        auto *more = v->findChild<QPushButton *>(QStringLiteral("showMore"));
        QVERIFY(more->isVisible());
        QTest::mouseClick(more, Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(v->runModel()->rowCount(), 4, 10000);
        QTest::mouseClick(more, Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(uuidsShown(*v), runs({"E", "D", "C", "B", "A"}), 10000);
        QVERIFY(!more->isVisible());
    }

    void vanishedDatabase_showsAnErrorNotACrash()
    {
        const QString copy = path(QStringLiteral("vanishing.sqlite"));
        QVERIFY(QFile::copy(db_, copy));
        HistoryViewOptions o;
        o.db_path = copy;
        HistoryView v(o);
        v.show();
        QVERIFY(settled(v));
        QVERIFY(v.selectRun(uuid_["A"]));
        QVERIFY(QFile::remove(copy));
        const QString pdf = path(QStringLiteral("vanished.pdf"));
        QVERIFY(!v.writeCertificate(0, pdf));
        QVERIFY(v.messageIsError());
        QVERIFY2(v.message().contains(copy) && v.message().contains(QStringLiteral("does not exist")), qPrintable(v.message()));
        QVERIFY(!QFile::exists(pdf));
        v.refresh();
        QVERIFY(settled(v));
        QVERIFY(v.messageIsError());
        QVERIFY2(v.message().contains(QStringLiteral("is gone")), qPrintable(v.message()));
        QCOMPARE(v.runModel()->rowCount(), 0);
        QVERIFY(!QFile::exists(copy));  // a reader never creates the database
    }

    void noDatabaseYet_isAnEmptyHistoryNotAnError()
    {
        HistoryViewOptions o;
        o.db_path = path(QStringLiteral("new-station/results.sqlite"));
        HistoryView v(o);
        QVERIFY(!v.loading());  // nothing to ask: no file yet
        QCOMPARE(v.runModel()->rowCount(), 0);
        QVERIFY(v.message().isEmpty());
        QVERIFY(!QFile::exists(o.db_path));
        QVERIFY(!v.findChild<QPushButton *>(QStringLiteral("certificate"))->isEnabled());
    }

    void notADatabase_namesTheFile()
    {
        const QString bogus = path(QStringLiteral("bogus.sqlite"));
        QFile f(bogus);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("this is not SQLite, just a text file that is long enough");
        f.close();
        HistoryViewOptions o;
        o.db_path = bogus;
        HistoryView v(o);
        QVERIFY(settled(v));
        QVERIFY(v.messageIsError());
        QVERIFY2(v.message().contains(bogus) && v.message().contains(QStringLiteral("not an SQLite database")), qPrintable(v.message()));
    }
};

QTEST_MAIN(TstHistoryView)
#include "tst_history_view.moc"
