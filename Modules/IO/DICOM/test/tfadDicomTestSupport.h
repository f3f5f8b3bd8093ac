#ifndef tfadDicomTestSupport_h
#define tfadDicomTestSupport_h

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace tfad::test
{
/** A fresh, empty folder for one test, under the build tree. */
inline std::filesystem::path
FreshFolder(const std::string & name)
{
  const auto * info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path folder =
    std::filesystem::path(TFAD_TEST_OUTPUT_DIR) / (std::string(info->test_suite_name()) + "." + info->name()) / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

/** ../shared/data/<relative>, or empty (and the test should skip) when absent. */
inline std::string
SharedData(const std::string & relative)
{
  const std::filesystem::path path = std::filesystem::path(TFAD_SHARED_DATA_DIR) / relative;
  return std::filesystem::exists(path) ? path.string() : std::string();
}

} // namespace tfad::test

#define TFAD_REQUIRE_SHARED_DATA(var, relative)                                                          \
  const std::string var = ::tfad::test::SharedData(relative);                                            \
  if (var.empty())                                                                                       \
  {                                                                                                      \
    GTEST_SKIP() << "shared test data " << (relative) << " is absent (expected under " TFAD_SHARED_DATA_DIR ")"; \
  }

#endif
