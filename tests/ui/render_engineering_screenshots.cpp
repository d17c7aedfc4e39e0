// Renders the engineering view's pages (offscreen QWidget::grab of the whole
// window, 1280x800) into PNGs, with an engineer signed in on a scratch
// database:
//   render_engineering_screenshots OUT_DIR
// engineering-profile.png (the default profile, valid), engineering-profile-
// invalid.png (a profile beyond the simulated table), engineering-devices.png
// (the built-in station with an edit pending and one refused),
// engineering-audit.png (the audit log after a few changes). Used by
// scripts/screenshots for docs/screenshots/.
#include "imualign/db/station_audit.h"
#include "imualign/ui/audit_page.h"
#include "imualign/ui/engineer_session.h"
#include "imualign/ui/engineering_view.h"
#include "imualign/ui/calculators_page.h"
#include "imualign/ui/main_window.h"
#include "imualign/ui/profile_page.h"
#include "imualign/ui/station_page.h"

#include "render_support.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <cstdio>

namespace {

void settle()
{
    for (int i = 0; i < 5; ++i)
        QCoreApplication::processEvents();
}

bool grab(QWidget &w, const QDir &out, const char *name)
{
    settle();
    const bool ok = w.grab().save(out.filePath(QString::fromLatin1(name)));
    std::printf("%s %s\n", ok ? "wrote" : "FAILED", qPrintable(out.filePath(QString::fromLatin1(name))));
    return ok;
}

}  // namespace

int main(int argc, char **argv)
{
    imualign::test::renderOffscreenByDefault();
    QApplication app(argc, argv);
    const std::optional<QDir> out_dir = imualign::test::renderOutputDir(argc, argv, "render_engineering_screenshots");
    if (!out_dir)
        return 2;
    QStandardPaths::setTestModeEnabled(true);  // the QSettings written here are not the user's
    QCoreApplication::setOrganizationName(QStringLiteral("imualign-render"));
    QCoreApplication::setApplicationName(QStringLiteral("render_engineering_screenshots"));
    QSettings().clear();
    const QDir &out = *out_dir;
    QTemporaryDir tmp;
    const QString db = tmp.filePath(QStringLiteral("results.sqlite"));
    imualign::db::StationAudit(db).addUser(QStringLiteral("m.keller"), imualign::db::kRoleEngineer, QStringLiteral("render-only-pass"),
                                           QStringLiteral("root"));

    imualign::ui::OperatorViewOptions o;
    o.db_path = db;
    o.profile = QStringLiteral("short");
    o.software_version = QStringLiteral(IMUALIGN_VERSION);
    o.source_revision = QStringLiteral(IMUALIGN_SOURCE_REVISION);
    imualign::ui::MainWindow w(o);
    w.resize(1280, 800);
    w.show();
    auto *session = w.engineerSession();
    session->signIn(QStringLiteral("m.keller"), QStringLiteral("wrong-guess-1"));
    if (session->signIn(QStringLiteral("m.keller"), QStringLiteral("render-only-pass")).result != imualign::ui::EngineerSession::Attempt::Ok) {
        std::fprintf(stderr, "render_engineering_screenshots: the sign-in failed\n");
        return 1;
    }
    auto *view = w.engineeringView();
    w.tabs()->setCurrentWidget(view);
    bool ok = true;

    auto *profiles = view->profilePage();
    view->showPage(profiles);
    profiles->showProfile(QStringLiteral("default"));
    ok &= grab(w, out, "engineering-profile.png");

    QFile in(QStringLiteral(":/imualign/profiles/short.json"));
    in.open(QIODevice::ReadOnly);
    QJsonObject p = QJsonDocument::fromJson(in.readAll()).object();
    QJsonArray steps = p[QStringLiteral("steps")].toArray();
    QJsonObject s0 = steps[2].toObject();
    s0[QStringLiteral("rates_dps")] = QJsonArray{400};
    steps[2] = s0;
    QJsonObject s1 = steps[4].toObject();
    s1[QStringLiteral("settle")] = QJsonObject{{"tolerance_dps", 0.05}, {"time_s", 0.1}, {"timeout_s", 0.5}, {"retries", 1}};
    steps[4] = s1;
    p[QStringLiteral("steps")] = steps;
    p[QStringLiteral("name")] = QStringLiteral("fast-sweep");
    const QString fast = tmp.filePath(QStringLiteral("fast-sweep.json"));
    QFile f(fast);
    f.open(QIODevice::WriteOnly);
    f.write(QJsonDocument(p).toJson());
    f.close();
    profiles->showProfile(fast);
    ok &= grab(w, out, "engineering-profile-invalid.png");
    profiles->showProfile(QStringLiteral("default"));
    profiles->useForRuns();

    auto *devices = view->stationPage();
    view->showPage(devices);
    const QString station = tmp.filePath(QStringLiteral("st03.json"));
    devices->findChild<QLineEdit *>(QStringLiteral("tableHost"))->setText(QStringLiteral("10.20.3.41"));
    devices->saveAs(station);
    devices->findChild<QComboBox *>(QStringLiteral("slotPort2"))->setCurrentText(QStringLiteral("/dev/pts/7"));
    devices->findChild<QComboBox *>(QStringLiteral("slotBaud3"))->setCurrentText(QStringLiteral("0"));
    ok &= grab(w, out, "engineering-devices.png");
    devices->findChild<QComboBox *>(QStringLiteral("slotBaud3"))->setCurrentText(QStringLiteral("921600"));
    devices->save();

    view->showPage(view->auditPage());
    ok &= grab(w, out, "engineering-audit.png");

    // A calculator inside the window at 1280x800: the form's columns stack and scroll.
    if (auto *calculators = view->findChild<imualign::ui::CalculatorsPage *>()) {
        view->showPage(calculators);
        calculators->showForm(imualign::ui::CalculatorsPage::Form::Plan);
        ok &= grab(w, out, "engineering-calculators.png");
    } else {
        std::fprintf(stderr, "render_engineering_screenshots: no calculators page in the engineering view\n");
        ok = false;
    }
    session->signOut();
    return ok ? 0 : 1;
}
