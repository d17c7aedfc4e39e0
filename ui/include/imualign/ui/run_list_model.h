#pragma once
// The history view's table: one row per run of a page of the results
// database (db::RunSummary), newest first as the store lists them. Display
// texts are formatted here; the run's uuid is under RunUuidRole in every
// column. Units shows the count; its tooltip lists the serials. Verdicts is
// the run's tally, or, with a serial filter, the verdict of the unit the
// filter names; a simulated run says so in Status.

#include "imualign/db/records.h"

#include <QAbstractTableModel>

#include <vector>

namespace imualign::ui {

class RunListModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Started, Run, Station, Fixture, Operator, Units, Verdicts, Status, ColumnCount };
    static constexpr int RunUuidRole = Qt::UserRole + 1;

    using QAbstractTableModel::QAbstractTableModel;

    void setRuns(std::vector<db::RunSummary> runs);
    // The serial filter of the rows (a substring, ASCII case-insensitive, as
    // the store matches it); empty: the Verdicts column shows the tally.
    void setUnitFilter(const QString &serial_contains);
    // The slot index of the run's first unit the filter names; -1: none (or no filter).
    static int filteredSlot(const QStringList &serials, const QString &serial_contains);
    const std::vector<db::RunSummary> &runs() const { return runs_; }
    // The row of the run, -1 when it is not on this page.
    int rowOf(const QString &uuid) const;

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    std::vector<db::RunSummary> runs_;
    QString unit_filter_;
};

// Display helpers shared by the history view's parts.
QString verdictText(db::Verdict v);          // "PASS", "FAIL", "ERROR", "PENDING"
QString statusText(db::RunStatus s);         // "passed", "failed", ... (translated)
QColor verdictColor(db::Verdict v);          // the operator view's tile colours
QColor statusColor(db::RunStatus s);
QString utcText(const QDateTime &t);         // "2026-12-13 20:49:34" (UTC), "-" when invalid

}  // namespace imualign::ui
