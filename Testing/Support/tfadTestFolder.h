#ifndef tfadTestFolder_h
#define tfadTestFolder_h

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace tfad::test
{
/** A fresh, empty folder for the running test under the build tree: SUITE.TEST, or SUITE.TEST/name. */
inline std::filesystem::path
FreshTestFolder(const std::string & name = {})
{
  const auto * info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path folder =
    std::filesystem::path(TFAD_TEST_OUTPUT_DIR) / (std::string(info->test_suite_name()) + "." + info->name());
  if (!name.empty())
  {
    folder /= name;
  }
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

} // namespace tfad::test

#endif
