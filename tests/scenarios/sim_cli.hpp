#pragma once
// Runs the real nanoswarm-sim program with arguments and captures its exit status and output
// (for the command-line tests). Output goes through files named after the running test.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#ifndef NANOSWARM_SIM_PATH
#error "NANOSWARM_SIM_PATH must name the nanoswarm-sim binary"
#endif

namespace simcli {

struct Result {
    int status = -1;
    std::string out;
    std::string err;
};

inline std::string slurp(const std::string& path) {
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

inline Result sim(const std::string& args) {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string base =
        ::testing::TempDir() + "nanoswarm_cli_" + test->test_suite_name() + "_" + test->name();
    const std::string cmd = std::string("'") + NANOSWARM_SIM_PATH + "' " + args + " >'" + base +
                            ".out' 2>'" + base + ".err'";
    const int raw = std::system(cmd.c_str());
    Result r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = slurp(base + ".out");
    r.err = slurp(base + ".err");
    return r;
}

}  // namespace simcli
