#ifndef tfadDicomTestSupport_h
#define tfadDicomTestSupport_h

#include "tfadPrerequisite.h"
#include "tfadTestFolder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace tfad::test
{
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
    TFAD_PREREQUISITE_MISSING(std::string("shared test data ") + (relative) + " is absent (expected under " TFAD_SHARED_DATA_DIR ")"); \
  }

#endif
