#pragma once
// A calibration run on a station, wired the same way for `imualign run` and
// imualign-gui: the station and profile files are checked (prepareRun), then
// a StationSession opens the results store, starts imualign-sim when
// simulating, opens the table and every unit's reader, the raw recordings and
// the run manifest, builds the run engine and runs it. No widgets, no console:
// the caller brings the observer and, off simulation, the operator.
//
// Threads: construct, open(), run() and destroy a session on one thread, the
// engine's (QtSql connections and the simulator's QProcess belong to the
// thread that made them). requestAbort() and unitStatus() may be called from
// any thread.

#include "imualign/core/profile.h"
#include "imualign/core/run_engine.h"
#include "imualign/devices/imu_reader.h"
#include "imualign/devices/station_config.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace imualign::station {

// Bad input (station file, profile, serials): the message names the option
// (--station, --profile, --units) and the value, as `imualign run` prints it.
class InputError : public std::runtime_error {
public:
    explicit InputError(const QString &message) : std::runtime_error(message.toStdString()) {}
};

inline const QString kBuiltinStation = QStringLiteral(":/imualign/stations/sim.json");

struct StationFile {
    QString path;
    QByteArray bytes;                 // for the record's SHA-256
    devices::StationConfig config;
    QString serial_pattern;           // the station's, else the store's default
};
// path empty: the built-in simulated station. Throws InputError.
StationFile loadStation(const QString &path);

// A file, or the name of a built-in profile ("default", "short"): the parsed
// profile and its text. Throws InputError (or the profile parser's error).
std::pair<Profile, QString> loadProfileArg(const QString &arg);

// The results database a run on this station writes: `db_arg` when given,
// else the station's database.path, else db::defaultDatabasePath().
QString databasePathFor(const QString &db_arg, const devices::StationConfig &config);

// What the engine may ask of the station (table limits, axes).
StationCapabilities capabilitiesOf(const devices::StationConfig &config);

// Why a serial cannot go into `slot` (pattern, or equal to an earlier one),
// empty when it can. Same rule as prepareRun().
QString serialProblem(const QStringList &serials, qsizetype slot, const QString &pattern);

struct RunRequest {
    QString station_path;             // empty: the built-in simulated station
    QString profile = QStringLiteral("default");
    QStringList serials;              // in slot order
    QString db_path;                  // empty: the station's database.path, else db::defaultDatabasePath()
    QString recordings_parent;        // empty: "recordings" beside the database
};

// Everything checked before anything opens.
struct PreparedRun {
    StationFile station;
    Profile profile;
    QString profile_text;
    QString profile_source;           // as given: a path or a built-in name
    StationCapabilities caps;
    QStringList serials;              // trimmed
    QString db_path;
    QString recordings_parent;
};
// Throws InputError naming the first problem.
PreparedRun prepareRun(const RunRequest &request);

struct SimulationOptions {
    bool enabled = false;
    quint64 seed = 1;
    QString truth_path;               // write the simulator's ground truth here (serials filled in)
    QStringList extra_args;           // passed to imualign-sim
    QString executable;               // empty: imualign-sim beside the running executable
};

struct Provenance {
    QString operator_name;
    QString software_version;
    QString source_revision;
};

class StationSession {
public:
    StationSession(PreparedRun run, SimulationOptions sim, Provenance provenance);
    ~StationSession();  // stops the readers, the table link and the simulator
    StationSession(const StationSession &) = delete;
    StationSession &operator=(const StationSession &) = delete;

    // Opens the store (a failing store throws db::StoreError), the simulator,
    // the table and the readers, and builds the engine. manual_operator
    // answers prompts off simulation (simulated: the simulated operator does).
    // Returns what went wrong for a person, empty when ready to run.
    QString open(RunObserver *observer, OperatorPort *manual_operator);
    // Blocks for the whole run; the readers are stopped when it returns.
    RunReport run();

    void requestAbort(const std::string &why);
    // Each open reader's status, in slot order (empty before open()).
    std::vector<devices::ReaderStatus> unitStatus() const;

    const PreparedRun &prepared() const { return run_; }
    const SimulationOptions &simulation() const { return sim_; }
    QString stationId() const;
    QString recordingsDir() const;
    int simModbusPort() const;

private:
    struct Parts;
    PreparedRun run_;
    SimulationOptions sim_;
    Provenance provenance_;
    std::unique_ptr<Parts> parts_;
    mutable std::mutex mutex_;        // guards the engine and readers' lifetime against the other threads
    std::string pending_abort_;
};

}  // namespace imualign::station
