#pragma once
// The operator view: one batch cycle, Load (scan the serials, slot 1
// focused) -> Run -> Result (one PASS / FAIL tile per unit with its own
// reasons, the reject instruction, the finish time) -> "Unload - scan next
// batch" (serials and tiles cleared, slot 1 focused); a scan over a result
// starts the next batch at once (the old tiles grey, the other slots empty).
// One instruction band (InstructionBand) always says the next action, the
// hands-off time left, the prompt with its wait, or the fault. Also the step
// list with progress, the devices' status and the live plots. It shows what
// the run engine reports (through RunController), worded by OperatorText.

#include "imualign/station/station_session.h"
#include "imualign/ui/run_controller.h"

#include <QWidget>

#include <functional>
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

class InstructionBand;
class LivePlotPanel;
class DevicePanel;
class SerialFields;
class OutboxMonitor;
class StepList;
class SoakPanel;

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
    // The clock of the waits the view shows (the prompt's wait, the time
    // left), in ms; empty: a monotonic clock. Tests set their own.
    std::function<qint64()> clock_ms;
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
    // The engineer role (MainWindow's session): Simulate is offered on a real
    // station file only to an engineer; on the built-in station to everyone.
    void setEngineer(bool engineer);
    bool simulateAllowed() const;
    // The station file is the built-in simulated one (or none given).
    static bool isBuiltinStation(const QString &path);

    enum class Batch { Load, Running, Result };
    Batch batch() const { return batch_; }

signals:
    void runFinished(const imualign::ui::RunOutcome &outcome);
    // An operator prompt went up (also in simulation, where it is answered for the operator).
    void promptShown(const QString &text);

private:
    void buildUi();
    QLayout *buildHeader();
    QFrame *buildUnitsPanel(int n_slots);
    QFrame *buildStepsPanel();
    void buildLiveAndResults(QVBoxLayout *root);
    void loadStation();
    void updateSubtitle();
    void updateSimulate();
    void resetSteps();
    // Checks slot k's serial; shows the reason inline. true when usable (or empty).
    bool checkSlot(int k);
    void onReturn(int k);
    void onEdited(int k);
    // The next batch: every slot but `keep` emptied (-1: all, the tiles go too;
    // else the tiles grey, they are the last batch's), banners cleared.
    void nextBatch(int keep);
    void onStart();
    void onEvent(const EngineEvent &event);
    void onStateEvent(const EngineEvent &event);
    void onPrompt(const EngineEvent &event);
    void showPose(const PoseView &view);
    void onFinished(const RunOutcome &outcome);
    void showTiles(const RunOutcome &outcome);
    void refreshDevices();
    // The devices panel's chamber line from the station file (link, map) and the profile (thermal or not).
    void updateChamberStation();
    void onSoak(const EngineEvent &event);
    void showSoakPanel(bool soaking);
    void setBatch(Batch batch);
    void updateBand();
    QString loadInstruction() const;
    qint64 nowMs() const;

    OperatorViewOptions options_;
    std::optional<station::StationFile> station_;
    std::optional<Profile> profile_;
    QString load_error_;
    RunController controller_;
    bool simulated_run_ = false;
    bool engineer_ = false;
    Batch batch_ = Batch::Load;

    QLabel *subtitle_ = nullptr;
    QCheckBox *simulate_ = nullptr;
    InstructionBand *band_ = nullptr;
    SerialFields *serials_ = nullptr;
    QPushButton *start_ = nullptr;
    QPushButton *next_batch_ = nullptr;
    QPushButton *abort_ = nullptr;
    StepList *steps_ = nullptr;
    QProgressBar *progress_ = nullptr;
    QLabel *time_left_ = nullptr;
    QLabel *state_ = nullptr;
    DevicePanel *devices_ = nullptr;
    OutboxMonitor *outbox_ = nullptr;
    LivePlotPanel *live_ = nullptr;
    SoakPanel *soak_ = nullptr;     // a thermal run's soak, in the live plots' place while soaking
    QFrame *live_frame_ = nullptr;
    bool live_attached_ = false;
    QFrame *results_ = nullptr;
    QLabel *summary_ = nullptr;
    QHBoxLayout *tiles_ = nullptr;
    QTimer *device_timer_ = nullptr;
    QTimer *band_timer_ = nullptr;

    int run_units_ = 0;
    QStringList run_serials_;
    RunState state_now_ = RunState::Idle;
    qint64 prompt_since_ms_ = -1;   // the prompt the engine waits on, since (view clock)
    std::optional<PoseView> pose_;  // a two-axis table: the pose shown on the band (this run's windows)
    double time_left_s_ = -1;       // the engine's estimate at the last window start
    qint64 time_left_at_ms_ = -1;
    QString result_instruction_;

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;
};

}  // namespace imualign::ui
