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
#include "imualign/devices/live_trace.h"
#include "imualign/devices/station_config.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <memory>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

namespace imualign::station {

// Which input of a run a problem is in. The station library words problems
// without naming how the input was given: the CLI prefixes its option
// (--station, --profile, --units), the GUI its own field.
enum class RunInput { Station, Profile, Units };

// Bad input (station file, profile, serials): the message names the value
// and what is wrong with it, for an engineer (the CLI prints it); input()
// says which input it is; problem(), slot() and value() say the same as a
// code with parameters, for the GUI to word for an operator (ui/input_text.h).
class InputError : public std::runtime_error {
public:
    enum class Problem {
        Other,               // the message is all there is
        FileUnreadable,      // value: the path
        StationInvalid,      // the station file's content (the message names the key)
        ProfileUnknown,      // value: the profile as given
        ProfileInvalid,      // the profile's content
        ProfileNotForStation,
        IdInvalid,           // the station's or fixture's id
        SerialNotAnId,       // slot, value: the serial
        SerialPattern,       // slot, value: the serial (the pattern stays in the message)
        SerialDuplicate,     // slot, earlier: the slot that holds it first
        NoFixture,
        TooManySerials,      // value: the count; earlier: the fixture's slots
    };
    InputError(RunInput input, const QString &message, Problem problem = Problem::Other, int slot = -1, QString value = {},
               int earlier = -1)
        : std::runtime_error(message.toStdString()), input_(input), problem_(problem), slot_(slot), value_(std::move(value)),
          earlier_(earlier)
    {
    }
    RunInput input() const { return input_; }
    Problem problem() const { return problem_; }
    int slot() const { return slot_; }        // 0-based; -1: none
    QString value() const { return value_; }
    int earlier() const { return earlier_; }  // see Problem

private:
    RunInput input_;
    Problem problem_;
    int slot_;
    QString value_;
    int earlier_;
};

// A station fault before the run starts: a device, port or file of the
// station could not be opened (the CLI exits 3, the GUI shows a fault).
// problem() and slot() say which, for the GUI's wording; the message is the
// engineer's.
class StationError : public std::runtime_error {
public:
    enum class Problem { Other, Simulator, TruthFile, NoOperator, DatabaseDirectory, PortNotOpened };
    explicit StationError(const QString &message, Problem problem = Problem::Other, int slot = -1, QString detail = {})
        : std::runtime_error(message.toStdString()), problem_(problem), slot_(slot), detail_(std::move(detail))
    {
    }
    Problem problem() const { return problem_; }
    int slot() const { return slot_; }          // 0-based; -1: none
    QString detail() const { return detail_; }  // the device's own words (a port's error), if any

private:
    Problem problem_;
    int slot_;
    QString detail_;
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

// What the engine may ask of the station (table limits, axes, the chamber's
// set-point range and ramp).
StationCapabilities capabilitiesOf(const devices::StationConfig &config);

// The one rule for a serial in a slot (0-based), shared by prepareRun() and
// the GUI's serial fields: it must be an id (core/id_text.h: printable, at
// most 256 characters), match the station's pattern and not equal the serial
// of an earlier slot. The caller words the result.
struct SerialIssue {
    enum class Kind { None, NotAnId, Pattern, Duplicate };
    Kind kind = Kind::None;
    qsizetype earlier_slot = -1;      // Duplicate: the first slot (0-based) that holds it
    explicit operator bool() const { return kind != Kind::None; }
};
SerialIssue checkSerial(const QStringList &serials, qsizetype slot, const QString &pattern);
// checkSerial worded for a message (1-based slot numbers are the caller's
// choice: this one names the slot as the serial list's index), empty when fine.
QString serialProblem(const QStringList &serials, qsizetype slot, const QString &pattern);

// The results database of a run on this station (and the one the GUI's
// history shows): `requested` when not empty, else the station's
// database.path, else db::defaultDatabasePath().
QString resolveDatabasePath(const QString &requested, const devices::StationConfig &config);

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
    // Throws StationError naming what could not be opened (nothing is left
    // running: the parts are destroyed on the way out).
    void open(RunObserver *observer, OperatorPort *manual_operator);
    // Blocks for the whole run; the readers are stopped when it returns.
    RunReport run();

    void requestAbort(const std::string &why);
    // Each open reader's status, in slot order (empty before open()).
    std::vector<devices::ReaderStatus> unitStatus() const;
    // The run's live trace (gyro rates per unit, the table's rate), fed by the
    // engine's sample and table taps; null before open(). Outlives the
    // session in the hands of whoever keeps it (a display after the run).
    std::shared_ptr<const devices::LiveTrace> liveTrace() const;

    const PreparedRun &prepared() const { return run_; }
    const SimulationOptions &simulation() const { return sim_; }
    QString stationId() const;
    QString recordingsDir() const;
    int simModbusPort() const;
    int simChamberPort() const;       // 0: no simulated chamber
    // The chamber's identity when a thermal profile connected it at open(); empty otherwise.
    QString chamberIdentity() const;

private:
    struct Parts;
    void openStore(Parts &p);
    void startSimulator(Parts &p, devices::StationConfig &cfg);
    void openChamber(Parts &p, const devices::StationConfig &cfg);
    std::vector<devices::ImuReader *> openReaders(Parts &p, const devices::StationConfig &cfg);
    void buildRun(Parts &p, const devices::StationConfig &cfg, const std::vector<devices::ImuReader *> &readers);
    PreparedRun run_;
    SimulationOptions sim_;
    Provenance provenance_;
    std::unique_ptr<Parts> parts_;
    mutable std::mutex mutex_;        // guards the engine and readers' lifetime against the other threads
    std::string pending_abort_;
};

}  // namespace imualign::station
