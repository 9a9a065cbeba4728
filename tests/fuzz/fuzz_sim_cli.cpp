// nanoswarm-sim's command line (app/sim/main_nanoswarm_sim.cpp, compiled into this target
// with its main renamed) and the controller-list parser behind it (app/sim/compare.cpp).
// The input is split at NUL and newline bytes into at most 16 arguments. Every command line must
// end with an exit status and a message, never a crash; nothing is run: a last
// `--set fuzz.nothing=1` makes every scenario, suite and comparison stop at its validation,
// before any simulation, file or plugin is touched. Arguments that would leave the process's
// own scratch state are neutralized first: `serve` (it would run until stopped) is not run,
// and a plugin path is replaced by one that does not exist. A `serve` command line goes to its
// parser, parseServeArgs (app/sim/serve_engine.cpp), instead. stdout is closed by the test's
// -close_fd_mask=1; stderr is sent to /dev/null during the call unless NS_FUZZ_VERBOSE is set.
#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/sim/compare.hpp"
#include "app/sim/serve_engine.hpp"
#include "fuzz_common.hpp"

int nanoswarm_sim_main(int argc, char** argv);

namespace {

std::vector<std::string> split(const uint8_t* data, std::size_t size) {
    std::vector<std::string> args(1);
    for (std::size_t i = 0; i < size && args.size() <= 16; ++i) {
        const char c = static_cast<char>(data[i]);
        if (c == '\0' || c == '\n') {
            args.emplace_back();
        } else if (args.back().size() < 200) {
            args.back() += c;
        }
    }
    return args;
}

int runQuietly(std::vector<std::string> args) {
    args.insert(args.begin(), "nanoswarm-sim");
    args.push_back("--set");
    args.push_back("fuzz.nothing=1");
    std::vector<char*> argv;
    for (std::string& a : args) {
        argv.push_back(a.data());
    }
    argv.push_back(nullptr);
    static const bool verbose = std::getenv("NS_FUZZ_VERBOSE") != nullptr;
    const int saved = verbose ? -1 : ::dup(STDERR_FILENO);
    if (saved >= 0) {
        const int null_fd = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
        ::dup2(null_fd, STDERR_FILENO);
        ::close(null_fd);
    }
    const int status = nanoswarm_sim_main(static_cast<int>(args.size()), argv.data());
    if (saved >= 0) {
        ::dup2(saved, STDERR_FILENO);
        ::close(saved);
    }
    return status;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    std::vector<std::string> args = split(data, size);
    for (const std::string& a : args) {
        try {
            for (const ns::sim::ControllerChoice& c : ns::sim::parseControllerList(a)) {
                (void)c;
            }
            (void)ns::sim::parseControllerChoice(a);
        } catch (const std::invalid_argument& e) {
            ns::crtp::fuzz::require(*e.what() != '\0');
        }
    }
    if (!args.empty() && args[0] == "serve") {
        // Its parser alone: a valid serve command line would run until stopped.
        try {
            (void)ns::sim::parseServeArgs(std::vector<std::string>(args.begin() + 1, args.end()));
        } catch (const std::invalid_argument& e) {
            ns::crtp::fuzz::require(*e.what() != '\0');
        }
        return 0;
    }
    for (std::string& a : args) {
        if (a.find("plugin:") != std::string::npos) {
            a = "plugin:/nonexistent/fuzz.so";
        }
    }
    const int status = runQuietly(args);
    // Either a listing (params, help) or a refusal: the trailing --set is never valid.
    ns::crtp::fuzz::require(status >= 0 && status <= 3);
    return 0;
}
