#pragma once
// imualign db user add|passwd|list (cmd_db_user.cpp).

#include <QStringList>

namespace imualign::cli {

// args[0] = "user".
int runDbUser(const QStringList &args);

}  // namespace imualign::cli
