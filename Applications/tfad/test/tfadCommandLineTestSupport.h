#ifndef tfadCommandLineTestSupport_h
#define tfadCommandLineTestSupport_h

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace tfad::test
{
struct Result
{
  int         exitCode = -1;
  std::string out;
  std::string err;
};

inline std::string
Slurp(const std::filesystem::path & path)
{
  std::ifstream      in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/** Runs a shell command with stdin closed; stdout and stderr kept apart. */
inline Result
Shell(const std::string & command)
{
  // One stderr file per test: ctest runs tests in parallel processes.
  const auto *                info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path errors = std::filesystem::path(TFAD_TEST_OUTPUT_DIR) /
                                       (std::string(info->test_suite_name()) + "." + info->name() + ".stderr");
  Result      result;
  FILE *      pipe = ::popen((command + " 2>" + errors.string() + " </dev/null").c_str(), "r");
  char        buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0)
  {
    result.out.append(buffer, n);
  }
  const int status = ::pclose(pipe);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.err = Slurp(errors);
  return result;
}

/** Runs `<shellPrefix> tfad <arguments>`; the prefix sets up the shell (e.g. "ulimit -f 50;"). */
inline Result
Tfad(const std::string & arguments, const std::string & shellPrefix = "")
{
  return Shell(shellPrefix + " " + std::string(TFAD_EXECUTABLE) + " " + arguments);
}

inline bool
Contains(const std::string & text, const std::string & part)
{
  return text.find(part) != std::string::npos;
}
} // namespace tfad::test

#endif
