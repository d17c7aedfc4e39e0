// Renders the engineering view's calculator forms (each with its article
// example loaded) and the noise page (a seeded synthetic 4-unit run through
// showRun with the default profile's averaging decision) at 1280x800:
//   render_calculator_screenshots OUT_DIR
// Used by scripts/screenshots for docs/screenshots/.
#include "synthetic_capture.h"

#include "imualign/core/profile.h"
#include "imualign/core/run_analysis.h"
#include "imualign/core/run_engine.h"
#include "imualign/ui/calculators_page.h"
#include "imualign/ui/noise_page.h"

#include "render_support.h"

#include <QApplication>
#include <QCheckBox>
#include <QLineEdit>
#include <QDir>
#include <QFile>

#include <cstdio>

int main(int argc, char **argv)
{
    imualign::test::renderOffscreenByDefault();
    QApplication app(argc, argv);
    const std::optional<QDir> out_dir = imualign::test::renderOutputDir(argc, argv, "render_calculator_screenshots");
    if (!out_dir)
        return 2;
    const QDir &out = *out_dir;

    using imualign::ui::CalculatorsPage;
    CalculatorsPage page;
    page.resize(1280, 800);
    page.show();
    const struct {
        CalculatorsPage::Form form;
        const char *file;
    } forms[] = {{CalculatorsPage::Form::Budget, "calculators-budget.png"},
                 {CalculatorsPage::Form::Requirement, "calculators-requirement.png"},
                 {CalculatorsPage::Form::Plan, "calculators-plan.png"}};
    // Example 2 plus the forward check of a unit inside the requirement.
    if (auto *check = page.requirement()->findChild<QCheckBox *>(QStringLiteral("checkAngles"))) {
        check->setChecked(true);
        page.requirement()->findChild<QLineEdit *>(QStringLiteral("angle-yz"))->setText(QStringLiteral("1.5"));
        page.requirement()->findChild<QLineEdit *>(QStringLiteral("angle-zz"))->setText(QStringLiteral("1"));
    }
    for (const auto &f : forms) {
        page.showForm(f.form);
        QCoreApplication::processEvents();
        if (!page.grab().save(out.filePath(QString::fromLatin1(f.file))))
            return 1;
    }

    QFile pf(QStringLiteral(":/imualign/profiles/default.json"));
    if (!pf.open(QIODevice::ReadOnly))
        return 1;
    const imualign::Profile profile = imualign::parseProfile(pf.readAll().toStdString(), "default.json");
    imualign::RunReport r;
    r.run_id = "3f6c2a10-5b7e-4d21-9c1a-7e0d4b2f9a61";
    std::vector<imualign::StaticNoise> noise;
    for (int k = 0; k < 4; ++k) {
        imualign::test::SyntheticNoise o;
        o.rate_hz = 820;
        o.seconds = 20;  // the default profile's static capture
        o.seed = 100 + std::uint64_t(k);
        o.arw_deg_per_rt_h = 0.3 + 0.02 * k;
        noise.push_back(imualign::characteriseStatic(imualign::test::syntheticCapture(o)));
    }
    std::vector<const imualign::StaticNoise *> ptrs;
    for (int k = 0; k < 4; ++k) {
        imualign::UnitRunData d;
        d.slot = k + 1;
        d.serial = QStringLiteral("IMU-24-%1").arg(117 + k, 4, 10, QLatin1Char('0')).toStdString();
        d.noise = noise[std::size_t(k)];
        r.data.push_back(d);
        ptrs.push_back(&noise[std::size_t(k)]);
    }
    r.averaging = imualign::decideAveraging(profile, imualign::expandProfile(profile), ptrs);
    imualign::ui::NoisePage noise_page;
    noise_page.resize(1280, 800);
    noise_page.show();
    noise_page.showRun(r);
    QCoreApplication::processEvents();
    return noise_page.grab().save(out.filePath(QStringLiteral("noise.png"))) ? 0 : 1;
}
