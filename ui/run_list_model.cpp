#include "imualign/ui/run_list_model.h"

#include <QColor>
#include <QFont>

namespace imualign::ui {

QString verdictText(db::Verdict v)
{
    switch (v) {
    case db::Verdict::Pass: return RunListModel::tr("PASS");
    case db::Verdict::Fail: return RunListModel::tr("FAIL");
    case db::Verdict::Error: return RunListModel::tr("ERROR");
    case db::Verdict::Pending: return RunListModel::tr("PENDING");
    }
    return {};
}

QString statusText(db::RunStatus s)
{
    switch (s) {
    case db::RunStatus::Running: return RunListModel::tr("running");
    case db::RunStatus::Passed: return RunListModel::tr("passed");
    case db::RunStatus::Failed: return RunListModel::tr("failed");
    case db::RunStatus::Aborted: return RunListModel::tr("aborted");
    case db::RunStatus::Error: return RunListModel::tr("error");
    }
    return {};
}

// Same colours as the operator view's tiles (operator_style.cpp): pass green,
// fail red, no result grey; an error amber so it reads apart from a failed unit.
QColor verdictColor(db::Verdict v)
{
    switch (v) {
    case db::Verdict::Pass: return QColor(0x1b, 0x87, 0x3f);
    case db::Verdict::Fail: return QColor(0xc6, 0x28, 0x28);
    case db::Verdict::Error: return QColor(0xc9, 0x6a, 0x00);
    case db::Verdict::Pending: return QColor(0x7b, 0x87, 0x94);
    }
    return {};
}

QColor statusColor(db::RunStatus s)
{
    switch (s) {
    case db::RunStatus::Passed: return verdictColor(db::Verdict::Pass);
    case db::RunStatus::Failed: return verdictColor(db::Verdict::Fail);
    case db::RunStatus::Error: return verdictColor(db::Verdict::Error);
    case db::RunStatus::Aborted: return QColor(0x52, 0x60, 0x6d);
    case db::RunStatus::Running: return QColor(0x26, 0x80, 0xc2);
    }
    return {};
}

QString utcText(const QDateTime &t)
{
    return t.isValid() ? t.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")) : QStringLiteral("-");
}

void RunListModel::setRuns(std::vector<db::RunSummary> runs)
{
    beginResetModel();
    runs_ = std::move(runs);
    endResetModel();
}

void RunListModel::setUnitFilter(const QString &serial_contains)
{
    beginResetModel();
    unit_filter_ = serial_contains.trimmed();
    endResetModel();
}

int RunListModel::filteredSlot(const QStringList &serials, const QString &serial_contains)
{
    const QString f = serial_contains.trimmed();
    if (f.isEmpty())
        return -1;
    for (qsizetype k = 0; k < serials.size(); ++k)
        if (serials[k].contains(f, Qt::CaseInsensitive))
            return int(k);
    return -1;
}

int RunListModel::rowOf(const QString &uuid) const
{
    for (std::size_t i = 0; i < runs_.size(); ++i)
        if (runs_[i].run_uuid == uuid)
            return int(i);
    return -1;
}

int RunListModel::rowCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : int(runs_.size()); }

int RunListModel::columnCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant RunListModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= int(runs_.size()))
        return {};
    const db::RunSummary &r = runs_[std::size_t(index.row())];
    if (role == RunUuidRole)
        return r.run_uuid;
    // The unit the serial filter names (its position in slot order), if any.
    const int unit = filteredSlot(r.serials, unit_filter_);
    const bool one_unit = unit >= 0 && std::size_t(unit) < r.verdicts.size();
    if (role == Qt::DisplayRole) {
        switch (index.column()) {
        case Started: return r.started_utc.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm"));
        case Run: return r.run_uuid.left(8);
        case Station: return r.station_id;
        case Fixture: return r.fixture_id;
        case Operator: return r.operator_name;
        case Units: return r.units;
        case Verdicts: {
            if (one_unit)
                return tr("%1: %2").arg(r.serials[unit], verdictText(r.verdicts[std::size_t(unit)]));
            QStringList parts;
            if (r.passed)
                parts << tr("%1 pass").arg(r.passed);
            if (r.failed)
                parts << tr("%1 fail").arg(r.failed);
            if (r.errors)
                parts << tr("%1 error").arg(r.errors);
            if (r.pending)
                parts << tr("%1 pending").arg(r.pending);
            return parts.join(QStringLiteral(" · "));
        }
        // Short, so the column shows it whole beside the others; the tooltip says it in full.
        case Status: return r.sim_seed ? tr("%1 · sim").arg(statusText(r.status)) : statusText(r.status);
        }
    }
    if (role == Qt::ToolTipRole) {
        if (index.column() == Started)
            return utcText(r.started_utc) + tr(" UTC");
        if (index.column() == Run)
            return r.run_uuid;
        if (index.column() == Units)
            return r.serials.join(QStringLiteral(", "));
        if (index.column() == Status && r.sim_seed)
            return tr("Simulated station (seed %1): not a calibration of physical hardware").arg(*r.sim_seed);
        if (index.column() == Verdicts && one_unit)
            return tr("The unit the serial filter names; the run: %1 pass, %2 fail, %3 error, %4 pending")
                .arg(r.passed).arg(r.failed).arg(r.errors).arg(r.pending);
    }
    if (role == Qt::ForegroundRole) {
        if (index.column() == Status)
            return statusColor(r.status);
        if (index.column() == Verdicts && one_unit)
            return verdictColor(r.verdicts[std::size_t(unit)]);
        if (index.column() == Verdicts)
            return r.failed ? verdictColor(db::Verdict::Fail)
                   : r.errors ? verdictColor(db::Verdict::Error)
                   : r.passed && r.passed == r.units ? verdictColor(db::Verdict::Pass)
                                                     : verdictColor(db::Verdict::Pending);
    }
    if (role == Qt::TextAlignmentRole && index.column() == Units)
        return int(Qt::AlignCenter);
    if (role == Qt::FontRole && (index.column() == Status || index.column() == Verdicts)) {
        QFont f;
        f.setBold(true);
        return f;
    }
    return {};
}

QVariant RunListModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Started: return tr("Started (UTC)");
    case Run: return tr("Run");
    case Station: return tr("Station");
    case Fixture: return tr("Fixture");
    case Operator: return tr("Operator");
    case Units: return tr("Units");
    case Verdicts: return tr("Verdicts");
    case Status: return tr("Status");
    }
    return {};
}

}  // namespace imualign::ui
