#pragma once
// The history view: the runs in the station's results database, newest
// first, in pages (the first `page_size`, "Show more" for the next), with
// filters (serial substring, started between two UTC dates, verdict, station);
// the selected run in full (RunDetailsPanel); a unit's M^-1 exported in the
// formats of `imualign db export`, its calibration certificate and the run's
// report as PDF (imualign::report, the same files as `imualign report`).
//
// Every read opens the database read-only for the moment it takes, so a
// file removed or replaced under the view is noticed at the next refresh.
// The list's query runs on a worker thread (RunListLoader); reading the one
// selected run and writing files stay on the GUI thread (milliseconds).
// Problems (no such database, an unwritable path, a run that cannot be
// certified) show in a banner above the table, never in a dialog: the
// methods that write take a path, and the buttons' file dialogs call them.

#include "imualign/db/exports.h"
#include "imualign/db/records.h"

#include <QThread>
#include <QWidget>

#include <optional>

class QCheckBox;
class QComboBox;
class QDateEdit;
class QFrame;
class QLabel;
class QLayout;
class QLineEdit;
class QPushButton;
class QTableView;
class QTimer;

namespace imualign::ui {

class RunDetailsPanel;
class RunListLoader;
class RunListModel;

struct HistoryViewOptions {
    QString db_path;          // empty: the station's database.path, else db::defaultDatabasePath()
    QString station_path;     // empty: the built-in simulated station
    int page_size = 500;      // runs per page of the table
};

class HistoryView : public QWidget {
    Q_OBJECT
public:
    explicit HistoryView(HistoryViewOptions options, QWidget *parent = nullptr);
    ~HistoryView() override;

    QString databasePath() const { return db_path_; }
    RunListModel *runModel() const { return model_; }
    RunDetailsPanel *details() const { return details_; }
    // Runs matching the filters in the database at the last refresh.
    qint64 totalRuns() const { return total_; }
    // A refresh is waiting for its query (which runs on a worker thread).
    bool loading() const { return loading_; }

    // The banner: empty when hidden.
    QString message() const;
    bool messageIsError() const { return message_error_; }

    // Selects the run's row (and shows it); false when it is not in the table.
    bool selectRun(const QString &uuid);
    QString selectedRun() const { return selected_uuid_; }
    bool selectUnit(int slot);
    int selectedSlot() const;

    // What the buttons do after their file dialog. Each re-reads the run from
    // the database, writes atomically (complete or nothing) and shows the
    // outcome in the banner; false when nothing was written.
    bool exportUnit(int slot, const QString &path, db::ExportFormat format);
    bool writeCertificate(int slot, const QString &path);
    bool writeRunReport(const QString &path);

public slots:
    // Re-reads the table (same filters, same page length), keeping the
    // selection. The query runs on a worker thread: refreshed() says when the
    // table shows its answer.
    void refresh();

signals:
    void refreshed();

private:
    void buildUi();
    QLayout *buildHeader();
    QWidget *buildFilters();
    QWidget *buildBanner();
    QWidget *buildRunList(QWidget *parent);
    QWidget *buildRunPanel(QWidget *parent);
    void connectUi();
    void onLoaded(quint64 generation, const imualign::db::RunPage &page, const QStringList &stations, const QString &error);
    void scheduleRefresh();
    void onSelectionChanged();
    void showMore();
    void updateActions();
    int filteredSlot(const db::RunDetails &run) const;
    void showMessage(const QString &text, bool error);
    db::RunFilter filter() const;
    // The selected run re-read from the database; shows the problem and
    // returns nullopt when it cannot be read.
    std::optional<db::RunDetails> loadRun(const QString &uuid, const QString &action);
    void onExportClicked();
    void onCertificateClicked();
    void onRunReportClicked();

    HistoryViewOptions options_;
    QString db_path_;
    QString db_problem_;      // why there is no database path (the station did not load)
    bool seen_db_ = false;    // the file was read once: its disappearance is an error, not a new station
    int limit_ = 0;
    qint64 total_ = 0;
    QString selected_uuid_;
    bool message_error_ = false;
    bool loading_ = false;
    quint64 generation_ = 0;  // of the latest list request
    QThread thread_;
    RunListLoader *loader_ = nullptr;

    QLineEdit *serial_ = nullptr;
    QCheckBox *dates_ = nullptr;
    QDateEdit *from_ = nullptr;
    QDateEdit *to_ = nullptr;
    QComboBox *verdict_ = nullptr;
    QComboBox *station_ = nullptr;
    QPushButton *refresh_ = nullptr;
    QLabel *db_label_ = nullptr;
    QFrame *banner_ = nullptr;
    QLabel *banner_text_ = nullptr;
    QTableView *table_ = nullptr;
    RunListModel *model_ = nullptr;
    QLabel *showing_ = nullptr;
    QPushButton *more_ = nullptr;
    RunDetailsPanel *details_ = nullptr;
    QPushButton *export_ = nullptr;
    QPushButton *certificate_ = nullptr;
    QPushButton *run_report_ = nullptr;
    QTimer *filter_timer_ = nullptr;
};

}  // namespace imualign::ui
