// Running the `phongrast` command line in a test: a fixture with a directory
// of its own per test, the process's exit code, stdout and stderr.
#pragma once

#include <gtest/gtest.h>

#include <unistd.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>

namespace fs = std::filesystem;

namespace phongrast::testing {

struct CliRun {
    int exitCode;
    std::string out, err;
};

inline std::string slurp(const fs::path& p)
{
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

class Cli : public ::testing::Test {
protected:
    void SetUp() override
    {
        // Suite, test and process: tests of the same name in other suites, or
        // another run of the suite at the same time, get directories of their own.
        const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = fs::temp_directory_path() / ("phongrast-cli-" + std::string(test->test_suite_name()) + "." +
                                           test->name() + "-" + std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    // Runs the CLI in the test's directory with no stdin, after `shellPrefix`
    // (say, a ulimit) in the same shell.
    CliRun run(const std::string& args, const std::string& shellPrefix = "")
    {
        const std::string cmd = "cd '" + dir.string() + "' && " + shellPrefix + "'" PHONGRAST_CLI_PATH "' " + args +
                                " > stdout.txt 2> stderr.txt < /dev/null";
        const int status = std::system(cmd.c_str());
        return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "stdout.txt"), slurp(dir / "stderr.txt")};
    }

    // Each of `cases` (arguments, a part of the message) fails with
    // exitCode and says so on stderr, with nothing on stdout.
    void expectFailures(std::initializer_list<std::pair<std::string, std::string>> cases, int exitCode)
    {
        for (const auto& [args, message] : cases) {
            const CliRun r = run(args);
            EXPECT_EQ(r.exitCode, exitCode) << args;
            EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
            EXPECT_TRUE(r.out.empty()) << args << ": " << r.out;
        }
    }

    fs::path dir;
};

} // namespace phongrast::testing
