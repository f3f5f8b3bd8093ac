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

/** Runs `<shellPrefix> tfad <arguments>` through /bin/sh with stdin closed; stdout and stderr
 *  kept apart. The prefix sets up the shell (e.g. "ulimit -f 50;"). */
inline Result
Tfad(const std::string & arguments, const std::string & shellPrefix = "")
{
  // One stderr file per test: ctest runs tests in parallel processes.
  const auto *                info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path errors = std::filesystem::path(TFAD_TEST_OUTPUT_DIR) /
                                       (std::string(info->test_suite_name()) + "." + info->name() + ".stderr");
  const std::string command =
    shellPrefix + " " + std::string(TFAD_EXECUTABLE) + " " + arguments + " 2>" + errors.string() + " </dev/null";
  Result      result;
  FILE *      pipe = ::popen(command.c_str(), "r");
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

inline bool
Contains(const std::string & text, const std::string & part)
{
  return text.find(part) != std::string::npos;
}
} // namespace tfad::test

#endif
