#pragma once
// The results store the run engine writes through and the UI/CLI read from.
//
// Guarantees of every implementation:
// - beginRun() makes the run durable with status Running before anything moves;
//   addStep() commits each step as it completes, so a crash loses at most the
//   step in progress.
// - finishRun() commits the outcome, the results and the run's chain hash in
//   one transaction; afterwards the run and everything under it is immutable.
// - All text is bound as parameters and stored literally.
// Failures throw StoreError with a message naming the operation and the
// database; nothing is half-written.

#include "imualign/db/records.h"

#include <QString>

#include <memory>
#include <span>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace imualign::db {

class StoreError : public std::runtime_error {
public:
    explicit StoreError(const QString &message) : std::runtime_error(message.toStdString()) {}
};

class ResultsStore {
public:
    virtual ~ResultsStore() = default;

    // Returns the run uuid (the header's, or a new one).
    virtual QString beginRun(const RunHeader &header) = 0;
    virtual void addStep(const QString &run_uuid, const StepRecord &step) = 0;
    // One table step for several units of the fixture, committed together.
    virtual void addSteps(const QString &run_uuid, std::span<const StepRecord> steps) = 0;
    virtual void addEvent(const QString &run_uuid, const QString &kind, const QString &actor,
                          const QString &message) = 0;
    virtual void finishRun(const QString &run_uuid, const RunOutcome &outcome) = 0;

    virtual std::vector<HistoryRow> unitHistory(const QString &serial) const = 0;
    virtual std::optional<UnitAlignment> latestPassingAlignment(const QString &serial) const = 0;
    // Yield is counted by whole UTC days: since/until are truncated to dates.
    virtual std::vector<YieldRow> yield(const StatsFilter &filter, YieldGroup group) const = 0;
    // Six misalignment angles and three scale errors over passing units.
    virtual std::vector<Distribution> distributions(const StatsFilter &filter) const = 0;
    // The first-order temperature coefficients (d/dT at the model's reference
    // temperature) over passing units with a temperature model of order >= 1:
    // bias_<a>_dps_per_c (3), scale_error_<a>_ppm_per_c (3, from the diagonal
    // of M), phi_<ab>_deg_per_c (6, from the off-diagonal, small angles);
    // always these 12, count 0 when no unit has one (docs/records.md).
    virtual std::vector<Distribution> thermalDistributions(const StatsFilter &filter) const = 0;
    // {serials tested, serials tested more than once} in the period.
    virtual std::pair<qint64, qint64> retests(const StatsFilter &filter) const = 0;
    // All of the above.
    StatsReport stats(const StatsFilter &filter) const
    {
        StatsReport r;
        r.yield_by_day = yield(filter, YieldGroup::Day);
        r.yield_by_station = yield(filter, YieldGroup::Station);
        r.yield_by_slot = yield(filter, YieldGroup::FixtureSlot);
        r.distributions = distributions(filter);
        r.thermal_distributions = thermalDistributions(filter);
        std::tie(r.serials_tested, r.serials_retested) = retests(filter);
        return r;
    }
    virtual CheckReport check() const = 0;
    // A run with everything under it (units, steps, results, events, raw-data
    // references); nullopt when no run has this uuid. Not pure so that a store
    // without it still builds: the default throws StoreError.
    virtual std::optional<RunDetails> runDetails(const QString &uuid) const
    {
        throw StoreError(QStringLiteral("run details of '%1': not supported by this store").arg(uuid));
    }
    // Runs matching `filter`, newest first, `limit` of them from `offset`, and
    // how many match in all; and every station that has recorded a run here.
    // The default throws StoreError, as runDetails does.
    virtual RunPage listRuns(const RunFilter &filter, int limit, int offset = 0) const
    {
        (void)filter, (void)limit, (void)offset;
        throw StoreError(QStringLiteral("run list: not supported by this store"));
    }
    virtual QStringList stationIds() const
    {
        throw StoreError(QStringLiteral("station list: not supported by this store"));
    }
};

// The station's own results database at `path` (SQLite), for readers such as
// the GUI that need only the ResultsStore interface. Read-only opens never
// create the file or take a lock between calls. Throws StoreError.
std::unique_ptr<ResultsStore> openStationStore(const QString &path, bool read_only);

}  // namespace imualign::db
