// The tests' own rule for missing prerequisites (Testing/Support/tfadPrerequisite.h).
#include "tfadPrerequisite.h"

#include <gtest/gtest-spi.h>

#include <cstdlib>

namespace
{
void
NeedsSomethingAbsent()
{
  TFAD_PREREQUISITE_MISSING("no such thing");
}
} // namespace

TEST(Prerequisite, AMissingOneFailsUnderCi)
{
  const char * before = std::getenv("CI");
  const std::string saved = before ? before : "";
  ::setenv("CI", "true", 1);
  EXPECT_TRUE(tfad::test::InCi());
  EXPECT_FATAL_FAILURE(NeedsSomethingAbsent(), "no such thing (CI=true: CI has every prerequisite, so this is a broken setup)");
  ::setenv("CI", "1", 1); // only "true" is CI's word for it
  EXPECT_FALSE(tfad::test::InCi());
  before ? ::setenv("CI", saved.c_str(), 1) : ::unsetenv("CI");
}
