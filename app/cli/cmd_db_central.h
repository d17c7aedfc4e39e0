#pragma once
// Shared by the db verbs that reach the line's central database (db sync,
// db stats/history --central).

#include "cli_common.h"

#include "imualign/db/central_config.h"
#include "imualign/db/postgres_store.h"

#include <QStringList>

#include <memory>

namespace imualign::cli {

// --central-config FILE (default ~/.config/imualign/central.json when present;
// IMUALIGN_CENTRAL_* variables override or replace it).
void addCentralConfigOption(VerbParser &p);
// The configuration; a ConfigError becomes a UsageError (exit 2).
db::CentralConfig centralConfig(const VerbParser &p);
// Opened read-only (no creation or migration): throws StoreError (exit 3).
std::unique_ptr<db::PostgresStore> openCentral(const VerbParser &p);

int runDbSync(const QStringList &args);

}  // namespace imualign::cli
