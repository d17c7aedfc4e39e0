#pragma once
// Where the programs find imualign's data files on disk (maps, stations,
// profiles, orientation pictures, SQL schemas, translations): one rule for
// every program and every layout. The directory is share/imualign beside the
// directory that holds the running executable: /usr/share/imualign for the
// Debian package (/usr/bin/imualign), <build>/share/imualign in a build tree
// (the build stages the same layout there, packaging/CMakeLists.txt), and
// wherever an extracted or relocated tree puts it. No path of the build or
// source tree is compiled in, so an installed program never reads them.
// The profiles, the simulated station and its register map are also compiled
// into the programs (":/imualign/..."), used when the file is not on disk.
// docs/install.md, "Where the files go".

#include <string>
#include <string_view>

namespace imualign {

// The absolute, cleaned path of <executable dir>/../share/imualign when that
// directory exists; empty when it does not or no QCoreApplication exists yet.
std::string dataDirectory();

// `relative` (e.g. "profiles/short.json") in dataDirectory() when that file
// exists, else the compiled-in copy ":/imualign/<relative>" when it exists,
// else empty (also for a directory).
std::string dataFile(std::string_view relative);

}  // namespace imualign
