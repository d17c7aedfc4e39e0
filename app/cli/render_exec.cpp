// imualign hands the verbs that draw (report, --plot) to imualign-render, the
// same CLI built with QtGui (app/cli/CMakeLists.txt), so that every other
// command starts without loading QtGui's libraries.
#include "cli_common.h"
#include "commands.h"

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <string>

#include <unistd.h>

namespace imualign::cli {

int execRenderer(int argc, char *argv[])
{
    char self[PATH_MAX];
    const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
    std::string path = "imualign-render";
    if (n > 0) {
        const std::string exe(self, static_cast<std::size_t>(n));
        path = exe.substr(0, exe.rfind('/') + 1) + "../libexec/imualign-render";
    }
    ::execv(path.c_str(), argv);
    // The verb only when it is one of ours: a command line's bytes are not echoed.
    const bool known = argc > 1 && (std::strcmp(argv[1], "report") == 0 || std::strcmp(argv[1], "adev") == 0);
    const char *verb = known ? argv[1] : "";
    std::fprintf(stderr, "imualign%s%s: cannot start %s, which draws reports and plots (%s): an incomplete installation?\n",
                 known ? " " : "", verb, path.c_str(), std::strerror(errno));
    return kExitStation;
}

}  // namespace imualign::cli
