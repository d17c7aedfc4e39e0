// libFuzzer targets for the JSON loaders, one per FUZZ_LOADER value:
// 0 station file, 1 profile, 2 register map, 3 run manifest. Invariants on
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

using namespace imualign;

namespace {

void check(bool ok)
{
    if (!ok)
        __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char *>(data), qsizetype(size));
    const bool strict_ok = strictJsonProblem(bytes.toStdString()).empty();
    bool loaded = false;
#if FUZZ_LOADER == 0
    // The base directory does not exist: a register_map path in the input
    // resolves to nothing, so the fuzzer cannot make it read files.
    const auto r = devices::parseStationConfig(bytes, QStringLiteral("fuzz"), QStringLiteral("/nonexistent-fuzz-dir"));
    loaded = r.ok();
    check(loaded || !r.error().message().empty());
#elif FUZZ_LOADER == 1
    try {
        parseProfile(bytes.toStdString(), "fuzz");
        loaded = true;
    } catch (const PreconditionError &e) {
        check(*e.what() != 0);
    }
#elif FUZZ_LOADER == 2
    const auto r = devices::parseRegisterMap(bytes, QStringLiteral("fuzz"));
    loaded = r.ok();
    check(loaded || !r.error().message().empty());
#elif FUZZ_LOADER == 3
    QString error;
    const auto m = devices::parseManifest(bytes, QStringLiteral("fuzz"), &error);
    loaded = m.has_value();
    check(loaded != !error.isEmpty() || (loaded && error.isEmpty()));
    if (m)
        check(devices::manifestProblem(*m).isEmpty());
#else
#error "FUZZ_LOADER must be 0..3"
#endif
    check(strict_ok || !loaded);
    return 0;
}
