// The numbering rule for people (core/numbering.h): slots and steps count
// from 1 in every text a person reads; 0-based indices stay in the data.
// One real simulated run of two units (imualign run --simulate over the real
// transports; the unit in slot 2 out of spec), then its texts are walked:
// the CLI's text output of run, analyze and db history, the certificates and
// the run report (pdftotext), the History view (every visible label, button,
// table cell and header) and the noise page. Each must name slot 2 for the
// second unit, and none may say slot 0 or step 0.
#include "../cli/cli_runner.h"
#include "synthetic_capture.h"

#include "imualign/core/run_analysis.h"
#include "imualign/core/run_engine.h"
#include "imualign/ui/history_view.h"
#include "imualign/ui/noise_page.h"
#include "imualign/ui/run_details_panel.h"

#include <QAbstractButton>
#include <QComboBox>
#include <QHeaderView>
#include <QLabel>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

using imualign::test::CliRun;
using imualign::test::runCli;
using imualign::test::pdfText;

namespace {

// A 0-based number where a person reads one: "slot 0", "slots 0-3", "Slot #0", "step 0", "#0".
const QRegularExpression kZeroBased(QStringLiteral("\\bslots?\\s*#?\\s*0(?![.\\d])|\\bstep\\s*#?\\s*0(?![.\\d])|(^|\\s)#0\\b"),
                                    QRegularExpression::CaseInsensitiveOption | QRegularExpression::MultilineOption);

QString zeroBasedIn(const QString &text)
{
    const QRegularExpressionMatch m = kZeroBased.match(text);
    if (!m.hasMatch())
        return {};
    const qsizetype from = std::max<qsizetype>(0, m.capturedStart() - 60);
    return text.mid(from, 140);
}


// Every text a person sees in `root`: labels, buttons, combo items, table cells and headers.
QStringList visibleTexts(QWidget *root)
{
    QStringList out;
    for (QLabel *l : root->findChildren<QLabel *>())
        if (l->isVisibleTo(root))
            out << l->text();
    for (QAbstractButton *b : root->findChildren<QAbstractButton *>())
        if (b->isVisibleTo(root))
            out << b->text() << b->toolTip();
    for (QComboBox *c : root->findChildren<QComboBox *>())
        for (int i = 0; i < c->count(); ++i)
            out << c->itemText(i);
    for (QTableView *t : root->findChildren<QTableView *>()) {
        const QAbstractItemModel *m = t->model();
        if (!m || !t->isVisibleTo(root))
            continue;
        for (int c = 0; c < m->columnCount(); ++c)
            out << m->headerData(c, Qt::Horizontal).toString();
        for (int r = 0; r < m->rowCount(); ++r) {
            out << m->headerData(r, Qt::Vertical).toString();
            for (int c = 0; c < m->columnCount(); ++c)
                out << m->index(r, c).data().toString() << m->index(r, c).data(Qt::ToolTipRole).toString();
        }
    }
    return out;
}

}  // namespace

class TstNumbering : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString uuid_;
    QString run_text_;
    QString db() const { return tmp_.filePath(QStringLiteral("results.sqlite")); }

    void noZeroBased(const QString &where, const QString &text)
    {
        const QString hit = zeroBasedIn(text);
        QVERIFY2(hit.isEmpty(), qPrintable(QStringLiteral("%1 says a 0-based number: ...%2...").arg(where, hit)));
    }

private slots:
    void initTestCase()
    {
        QVERIFY(tmp_.isValid());
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY2(!QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty(), "pdftotext is missing: scripts/setup installs poppler-utils");
        // The walk itself: it finds what it must, and passes what it must.
        QVERIFY(!zeroBasedIn(QStringLiteral("stream slot 0: 100 frames")).isEmpty());
        QVERIFY(!zeroBasedIn(QStringLiteral("fx, slot 0 (slots 0-3)")).isEmpty());
        QVERIFY(!zeroBasedIn(QStringLiteral("#0 Static capture")).isEmpty());
        QVERIFY(!zeroBasedIn(QStringLiteral("Step 0")).isEmpty());
        QVERIFY(zeroBasedIn(QStringLiteral("slot 1 (N-001), 0.5 s; slot 10; step 1; 0.04 deg")).isEmpty());

        // Text output, not --json: what a person reads.
        const CliRun r = runCli({"run", "--simulate", "--seed", "5", "--profile", "short", "--units", "N-001,N-002", "--db", db(),
                                 "--operator", "operator", "--sim-arg=--imu-misalign=1:4", imualign::test::simRateArg()},
                                240000);
        QVERIFY2(r.exit_code == 1, qPrintable(r.err + r.out.right(1500)));
        run_text_ = r.out + r.err;
        const QRegularExpressionMatch m = QRegularExpression(QStringLiteral("[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}")).match(run_text_);
        QVERIFY2(m.hasMatch(), qPrintable(run_text_.left(2000)));
        uuid_ = m.captured(0);
    }

    void cliTextOutput_runAnalyzeHistory_countFromOne()
    {
        noZeroBased(QStringLiteral("imualign run"), run_text_);
        QVERIFY2(run_text_.contains(QRegularExpression(QStringLiteral("^slot 2\\s+N-002\\s+FAIL"), QRegularExpression::MultilineOption)),
                 qPrintable(run_text_.left(3000)));
        QVERIFY(run_text_.contains(QRegularExpression(QStringLiteral("^slot 1\\s+N-001\\s+PASS"), QRegularExpression::MultilineOption)));

        const CliRun a = runCli({"analyze", QDir(tmp_.filePath(QStringLiteral("recordings"))).filePath(uuid_)}, 120000);
        QVERIFY2(a.exit_code == 1, qPrintable(a.err + a.out.left(1500)));
        noZeroBased(QStringLiteral("imualign analyze"), a.out + a.err);
        QVERIFY2(a.out.contains(QRegularExpression(QStringLiteral("^slot 2\\s+N-002"), QRegularExpression::MultilineOption)), qPrintable(a.out.left(2000)));

        const CliRun h = runCli({"db", "history", "N-002", "--db", db()});
        QCOMPARE(h.exit_code, 0);
        noZeroBased(QStringLiteral("imualign db history"), h.out);
        QVERIFY2(h.out.contains(QRegularExpression(QStringLiteral("%1\\s+\\S+\\s+2\\s+failed").arg(uuid_))), qPrintable(h.out));
    }

    void certificatesAndRunReport_countFromOne()
    {
        for (const char *serial : {"N-001", "N-002"}) {
            const QString pdf = tmp_.filePath(QStringLiteral("%1.pdf").arg(QLatin1String(serial)));
            const CliRun c = runCli({"report", "unit", serial, "--db", db(), "--out", pdf}, 120000);
            QVERIFY2(c.exit_code == 0, qPrintable(c.err));
            const QString text = pdfText(pdf);
            QVERIFY2(!text.isEmpty(), "pdftotext gave no text");
            noZeroBased(QStringLiteral("certificate of %1").arg(QLatin1String(serial)), text);
            const int slot = QLatin1String(serial) == QLatin1String("N-001") ? 1 : 2;
            QVERIFY2(text.contains(QRegularExpression(QStringLiteral("slot %1 of \\d+").arg(slot))), qPrintable(text.left(3000)));
            QVERIFY(text.contains(QStringLiteral("-S%1").arg(slot)));  // the certificate number
            // The operator's name once: it is the role's own word here.
            QVERIFY2(text.contains(QStringLiteral("Calibrated by: operator")) && !text.contains(QStringLiteral("operator (operator)")),
                     qPrintable(text.right(1500)));
        }
        const QString pdf = tmp_.filePath(QStringLiteral("run.pdf"));
        const CliRun r = runCli({"report", "run", uuid_, "--db", db(), "--out", pdf}, 120000);
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        const QString text = pdfText(pdf);
        noZeroBased(QStringLiteral("run report"), text);
        QVERIFY2(text.contains(QStringLiteral("Slot 2 (N-002), fail")), qPrintable(text.left(4000)));
        QVERIFY(text.contains(QStringLiteral("SIMULATED STATION (seed 5)")));
    }

    void historyView_countsFromOne()
    {
        imualign::ui::HistoryViewOptions o;
        o.db_path = db();
        imualign::ui::HistoryView v(o);
        v.resize(1440, 900);
        v.show();
        QVERIFY(QTest::qWaitFor([&] { return !v.loading(); }, 10000));
        QVERIFY(v.selectRun(uuid_));
        for (int slot : {0, 1}) {
            QVERIFY(v.selectUnit(slot));
            const QStringList texts = visibleTexts(&v);
            for (const QString &t : texts)
                noZeroBased(QStringLiteral("History (unit %1)").arg(slot + 1), t);
            QCOMPARE(v.findChild<QLabel *>(QStringLiteral("unitTitle"))->text(),
                     QStringLiteral("N-00%1  ·  slot %1").arg(slot + 1));
        }
        const auto *steps = v.findChild<QTableWidget *>(QStringLiteral("steps"));
        QVERIFY(steps && steps->rowCount() > 1);
        for (int r = 0; r < steps->rowCount(); ++r)
            QCOMPARE(steps->item(r, 0)->text(), QString::number(r + 1));
    }

    void noisePage_countsFromOne()
    {
        imualign::RunReport report;
        report.run_id = uuid_.toStdString();
        for (int k = 0; k < 2; ++k) {
            imualign::UnitRunData d;
            d.slot = k;
            d.serial = "N-00" + std::to_string(k + 1);
            imualign::test::SyntheticNoise n;
            n.seed = std::uint64_t(30 + k);
            d.noise = imualign::characteriseStatic(imualign::test::syntheticCapture(n));
            report.data.push_back(d);
        }
        imualign::ui::NoisePage page;
        page.resize(1280, 800);
        page.show();
        page.showRun(report);
        QStringList all;
        for (int k = 0; k < 2; ++k) {
            page.selectUnit(k);
            for (const QString &t : visibleTexts(&page)) {
                noZeroBased(QStringLiteral("noise page (unit %1)").arg(k + 1), t);
                all << t;
            }
        }
        QVERIFY2(all.join(QLatin1Char('\n')).contains(QStringLiteral("slot 2")), qPrintable(all.join(QLatin1Char('\n')).left(2000)));
    }
};

QTEST_MAIN(TstNumbering)
#include "tst_numbering.moc"
