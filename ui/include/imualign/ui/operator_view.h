#pragma once
// The operator view: serial numbers per fixture slot, Start / Abort, the
// prompt and fault banners, the step list with progress and time left, the
// devices' status, and one PASS / FAIL tile per unit at the end. It shows
// what the run engine reports (through RunController) and computes nothing.

#include "imualign/station/station_session.h"
#include "imualign/ui/run_controller.h"

#include <QWidget>

#include <optional>
#include <vector>

class QCheckBox;
class QFrame;
class QGridLayout;
class QHBoxLayout;
class QLayout;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTimer;
class QVBoxLayout;

namespace imualign::ui {

class LivePlotPanel;
class DevicePanel;
class OutboxMonitor;
class StepList;

struct OperatorViewOptions {
    QString station_path;                          // empty: the built-in simulated station
    QString profile = QStringLiteral("default");   // a file or a built-in name
    QString db_path;                               // empty: the station's, else the default
    QString recordings_parent;                     // empty: beside the database
    QString operator_name;
    quint64 sim_seed = 1;
    QStringList sim_args;                          // passed to imualign-sim
    QString sim_executable;                        // empty: beside this executable
    QString software_version;
    QString source_revision;
    int backlog_poll_ms = 3000;                    // the outbox backlog's polling period
    double backlog_warn_age_s = 3600;              // the backlog shows as a warning past this age
};

class OperatorView : public QWidget {
    Q_OBJECT
public:
    explicit OperatorView(OperatorViewOptions options, QWidget *parent = nullptr);
    ~OperatorView() override;

    bool running() const;

    // The profile (a file or a built-in name) and the station file (empty:
    // the built-in one) of the next run, as the engineering view sets them.
    // Refused while a run is in progress or when the file does not load:
    // returns why, empty when taken. The fixture's slot fields stay as built
    // (a station with another slot count takes effect at the next start).
    QString setProfile(const QString &profile);
    QString setStationPath(const QString &path);
    QString profile() const { return options_.profile; }
    QString stationPath() const { return options_.station_path; }

signals:
    void runFinished(const imualign::ui::RunOutcome &outcome);
    // An operator prompt went up (also in simulation, where it is answered for the operator).
    void promptShown(const QString &text);

private:
    void buildUi();
    QLayout *buildHeader();
    void buildBanners(QVBoxLayout *root);
    QFrame *buildUnitsPanel(int n_slots);
    QFrame *buildStepsPanel();
    void buildLiveAndResults(QVBoxLayout *root);
    void loadStation();
    void updateSubtitle();
    void resetSteps();
    // Checks slot k's serial; shows the reason inline. true when usable (or empty).
    bool checkSlot(int k);
    void onReturn(int k);
    void onStart();
    void onEvent(const EngineEvent &event);
    void onFinished(const RunOutcome &outcome);
    void showFault(const QString &headline, const QString &text);
    void showTiles(const RunOutcome &outcome);
    void refreshDevices();
    void setRunning(bool running);

    OperatorViewOptions options_;
    std::optional<station::StationFile> station_;
    std::optional<Profile> profile_;
    QString load_error_;
    RunController controller_;
    bool simulated_run_ = false;

    QLabel *subtitle_ = nullptr;
    QCheckBox *simulate_ = nullptr;
    QFrame *prompt_banner_ = nullptr;
    QLabel *prompt_text_ = nullptr;
    QLabel *prompt_note_ = nullptr;
    QLabel *prompt_picture_ = nullptr;
    QPushButton *prompt_continue_ = nullptr;
    QPushButton *prompt_abort_ = nullptr;
    QFrame *fault_banner_ = nullptr;
    QLabel *fault_headline_ = nullptr;
    QLabel *fault_text_ = nullptr;
    std::vector<QLineEdit *> serials_;
    std::vector<QLabel *> serial_errors_;
    QPushButton *start_ = nullptr;
    QPushButton *abort_ = nullptr;
    StepList *steps_ = nullptr;
    QProgressBar *progress_ = nullptr;
    QLabel *time_left_ = nullptr;
    QLabel *state_ = nullptr;
    DevicePanel *devices_ = nullptr;
    OutboxMonitor *outbox_ = nullptr;
    LivePlotPanel *live_ = nullptr;
    QFrame *live_frame_ = nullptr;
    bool live_attached_ = false;
    QFrame *results_ = nullptr;
    QLabel *summary_ = nullptr;
    QHBoxLayout *tiles_ = nullptr;
    QTimer *device_timer_ = nullptr;

    int run_units_ = 0;
};

}  // namespace imualign::ui
