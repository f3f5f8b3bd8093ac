#ifndef tfadPrerequisite_h
#define tfadPrerequisite_h

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace tfad::test
{
/** True under CI=true: there every prerequisite (AVX2, Chromium, the shared real CT) is part of
 *  the setup, so a missing one is a broken setup, not a reason to skip. */
inline bool
InCi()
{
  const char * ci = std::getenv("CI");
  return ci != nullptr && std::strcmp(ci, "true") == 0;
}
} // namespace tfad::test

/** Skips the test for a missing prerequisite, or fails it under CI=true (tfad::test::InCi). */
#define TFAD_PREREQUISITE_MISSING(message)                                                                     \
  do                                                                                                           \
  {                                                                                                            \
    const std::string tfadMissing = (message);                                                                 \
    if (::tfad::test::InCi())                                                                                  \
    {                                                                                                          \
      FAIL() << tfadMissing << " (CI=true: CI has every prerequisite, so this is a broken setup)";             \
    }                                                                                                          \
    GTEST_SKIP() << tfadMissing;                                                                               \
  } while (false)

#endif
