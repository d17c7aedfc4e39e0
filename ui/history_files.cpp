// The history view's files: a unit's M^-1 in the formats of `imualign db
// export`, its certificate and the run's report (imualign::report), each
// written atomically after re-reading the run, with the outcome in the
// banner; and the buttons' file dialogs in front of them.
#include "imualign/ui/history_view.h"

#include "imualign/ui/run_details_panel.h"
#include "imualign/ui/run_list_model.h"

#include "imualign/report/report.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QSaveFile>

#include <algorithm>

namespace imualign::ui {
namespace {

QString formatName(db::ExportFormat f)
{
    switch (f) {
    case db::ExportFormat::Json: return QStringLiteral("JSON");
    case db::ExportFormat::Csv: return QStringLiteral("CSV");
    case db::ExportFormat::CHeader: return QStringLiteral("C header");
    }
    return {};
}

}  // namespace

bool HistoryView::exportUnit(int slot, const QString &path, db::ExportFormat format)
{
    const QString action = tr("Export matrix");
    const auto run = loadRun(selected_uuid_, action);
    if (!run)
        return false;
    const auto unit = std::find_if(run->header.units.begin(), run->header.units.end(), [&](const db::RunUnit &u) { return u.slot == slot; });
    const auto result = std::find_if(run->units.begin(), run->units.end(), [&](const db::UnitResult &u) { return u.slot == slot; });
    if (unit == run->header.units.end() || result == run->units.end()) {
        showMessage(tr("%1: run %2 has no unit in slot %3").arg(action, run->header.uuid).arg(slot + 1), true);
        return false;
    }
    // As `imualign db export`: only a passing alignment goes to a host or firmware.
    if (result->verdict != db::Verdict::Pass) {
        showMessage(tr("%1: %2 did not pass in run %3 (%4): only a passing unit's M⁻¹ is exported")
                        .arg(action, unit->serial, run->header.uuid.left(8), verdictText(result->verdict)),
                    true);
        return false;
    }
    const auto alignment = db::alignmentOf(*run, slot);
    if (!alignment) {
        showMessage(tr("%1: %2 has no matrix in run %3").arg(action, unit->serial, run->header.uuid.left(8)), true);
        return false;
    }
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly)) {
        showMessage(tr("%1: cannot write '%2': %3").arg(action, path, f.errorString()), true);
        return false;
    }
    const QByteArray bytes = db::exportAlignment(*alignment, format);
    if (f.write(bytes) != bytes.size() || !f.commit()) {
        showMessage(tr("%1: cannot write '%2': %3").arg(action, path, f.errorString()), true);
        return false;
    }
    showMessage(tr("Wrote %1: M⁻¹ of %2 (run %3) as %4.").arg(path, unit->serial, run->header.uuid.left(8), formatName(format)), false);
    return true;
}

bool HistoryView::writeCertificate(int slot, const QString &path)
{
    const QString action = tr("Certificate");
    const auto run = loadRun(selected_uuid_, action);
    if (!run)
        return false;
    const report::WriteResult r = report::writeUnitCertificate(*run, slot, path);
    if (!r.ok()) {
        showMessage(tr("%1: %2").arg(action, r.error), true);
        return false;
    }
    const auto unit = std::find_if(run->header.units.begin(), run->header.units.end(), [&](const db::RunUnit &u) { return u.slot == slot; });
    showMessage(tr("Wrote %1 (%n page(s)): certificate of %2, run %3.", nullptr, r.pages).arg(path, unit->serial, run->header.uuid.left(8)), false);
    return true;
}

bool HistoryView::writeRunReport(const QString &path)
{
    const QString action = tr("Run report");
    const auto run = loadRun(selected_uuid_, action);
    if (!run)
        return false;
    const report::WriteResult r = report::writeRunReport(*run, path);
    if (!r.ok()) {
        showMessage(tr("%1: %2").arg(action, r.error), true);
        return false;
    }
    showMessage(tr("Wrote %1 (%n page(s)): report of run %2.", nullptr, r.pages).arg(path, run->header.uuid.left(8)), false);
    return true;
}

void HistoryView::onExportClicked()
{
    const auto &run = details_->run();
    const int slot = details_->selectedSlot();
    if (!run || slot < 0)
        return;
    const auto unit = std::find_if(run->header.units.begin(), run->header.units.end(), [&](const db::RunUnit &u) { return u.slot == slot; });
    const QString serial = unit == run->header.units.end() ? QStringLiteral("unit") : unit->serial;
    const QString json = tr("JSON (*.json)"), csv = tr("CSV (*.csv)"), header = tr("C header (*.h)");
    QString chosen = json;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the M⁻¹ of %1").arg(serial),
                                                      QFileInfo(db_path_).dir().filePath(serial + QStringLiteral("-alignment.json")),
                                                      QStringList{json, csv, header}.join(QStringLiteral(";;")), &chosen);
    if (path.isEmpty())
        return;
    const db::ExportFormat format = chosen == csv      ? db::ExportFormat::Csv
                                    : chosen == header ? db::ExportFormat::CHeader
                                                       : db::ExportFormat::Json;
    exportUnit(slot, path, format);
}

void HistoryView::onCertificateClicked()
{
    const auto &run = details_->run();
    const int slot = details_->selectedSlot();
    if (!run || slot < 0)
        return;
    const auto unit = std::find_if(run->header.units.begin(), run->header.units.end(), [&](const db::RunUnit &u) { return u.slot == slot; });
    const QString serial = unit == run->header.units.end() ? QStringLiteral("unit") : unit->serial;
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Certificate of %1").arg(serial),
        QFileInfo(db_path_).dir().filePath(QStringLiteral("%1-%2.pdf").arg(serial, run->header.uuid.left(8))), tr("PDF (*.pdf)"));
    if (!path.isEmpty())
        writeCertificate(slot, path);
}

void HistoryView::onRunReportClicked()
{
    const auto &run = details_->run();
    if (!run)
        return;
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Report of run %1").arg(run->header.uuid.left(8)),
        QFileInfo(db_path_).dir().filePath(QStringLiteral("run-%1.pdf").arg(run->header.uuid.left(8))), tr("PDF (*.pdf)"));
    if (!path.isEmpty())
        writeRunReport(path);
}

}  // namespace imualign::ui
