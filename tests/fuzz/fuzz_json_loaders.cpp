// libFuzzer target for the JSON loaders, one binary for the four of them
// (one link instead of four): $IMUALIGN_FUZZ_LOADER picks station, profile,
// map or manifest (run_fuzz_loaders.sh runs one session each). Invariants on
// every input (a violation traps, and libFuzzer reports the input):
// - no crash, no sanitizer report, no exception other than the loader's
//   documented error (the profile's PreconditionError);
// - the answer is a value or an error with a message, never both nor neither;
// - an input the strict reader refuses (syntax, top-level array, a key given
//   twice) is refused by the loader too.
#include "imualign/core/errors.h"
#include "imualign/core/input_file.h"
#include "imualign/core/profile.h"
#include "imualign/devices/register_map.h"
#include "imualign/devices/run_manifest.h"
#include "imualign/devices/station_config.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

using namespace imualign;

namespace {

void check(bool ok)
{
    if (!ok)
        __builtin_trap();
}

enum class Loader { Station, Profile, Map, Manifest };
Loader g_loader = Loader::Station;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    const char *name = std::getenv("IMUALIGN_FUZZ_LOADER");
    const char *const names[] = {"station", "profile", "map", "manifest"};
    for (int k = 0; name && k < 4; ++k)
        if (std::strcmp(name, names[k]) == 0) {
            g_loader = static_cast<Loader>(k);
            return 0;
        }
    std::fprintf(stderr, "fuzz_json_loaders: set IMUALIGN_FUZZ_LOADER to station, profile, map or manifest\n");
    std::exit(2);
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char *>(data), qsizetype(size));
    const bool strict_ok = strictJsonProblem(bytes.toStdString()).empty();
    bool loaded = false;
    switch (g_loader) {
    case Loader::Station: {
        // The base directory does not exist: a register_map path in the input
        // resolves to nothing, so the fuzzer cannot make it read files.
        const auto r = devices::parseStationConfig(bytes, QStringLiteral("fuzz"), QStringLiteral("/nonexistent-fuzz-dir"));
        loaded = r.ok();
        check(loaded || !r.error().message().empty());
        break;
    }
    case Loader::Profile:
        try {
            parseProfile(bytes.toStdString(), "fuzz");
            loaded = true;
        } catch (const PreconditionError &e) {
            check(*e.what() != 0);
        }
        break;
    case Loader::Map: {
        const auto r = devices::parseRegisterMap(bytes, QStringLiteral("fuzz"));
        loaded = r.ok();
        check(loaded || !r.error().message().empty());
        break;
    }
    case Loader::Manifest: {
        QString error;
        const auto m = devices::parseManifest(bytes, QStringLiteral("fuzz"), &error);
        loaded = m.has_value();
        check(loaded != !error.isEmpty() || (loaded && error.isEmpty()));
        if (m)
            check(devices::manifestProblem(*m).isEmpty());
        break;
    }
    }
    check(strict_ok || !loaded);
    return 0;
}
