#include "tfadMemoryLimit.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>

namespace
{
/** Sets TFAD_MEMORY_LIMIT for one scope. */
class LimitScope
{
public:
  explicit LimitScope(const char * value) { ::setenv("TFAD_MEMORY_LIMIT", value, 1); }
  ~LimitScope() { ::unsetenv("TFAD_MEMORY_LIMIT"); }
};

std::string
ErrorOf(std::initializer_list<std::uint64_t> factors)
{
  try
  {
    tfad::RequireMemory(factors, "the volume");
  }
  catch (const std::runtime_error & e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(MemoryLimit, ComesFromTheEnvironmentOrTheMachine)
{
  EXPECT_GT(tfad::MemoryLimit(), std::uint64_t(1) << 26);
  {
    LimitScope limit("3G");
    EXPECT_EQ(tfad::MemoryLimit(), std::uint64_t(3) << 30);
  }
  {
    LimitScope limit("1000");
    EXPECT_EQ(tfad::MemoryLimit(), 1000u);
  }
  for (const char * bad : { "lots", "-1", "+5", " 5", "0", "5X" })
  {
    LimitScope limit(bad);
    try
    {
      tfad::MemoryLimit();
      ADD_FAILURE() << bad << " accepted";
    }
    catch (const std::runtime_error & e)
    {
      EXPECT_EQ(std::string(e.what()), "TFAD_MEMORY_LIMIT '" + std::string(bad) + "': not a byte count (e.g. 8G, 512M, 1000000)");
    }
  }
}

TEST(MemoryLimit, AnAddressSpaceLimitLowersIt)
{
  // In a child: the limit is the process's, and this one must not be left with it.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    // Nothing is allocated past the new limit (a sanitizer's allocator would fail there).
    ::setenv("TFAD_MEMORY_LIMIT", "8G", 1); // asking for more than the process may have gives what it may
    const rlimit space{ rlim_t(3) << 30, rlim_t(3) << 30 };
    const bool   set = ::setrlimit(RLIMIT_AS, &space) == 0;
    const bool   capped = tfad::MemoryLimit() == (std::uint64_t(3) << 30);
    ::unsetenv("TFAD_MEMORY_LIMIT");
    const bool lowered = tfad::MemoryLimit() == (std::uint64_t(3) << 30);
    ::_exit(set && capped && lowered ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
}

TEST(MemoryLimit, AllocationsPastItOrPast64BitsAreRefusedWithTheirSize)
{
  LimitScope limit("1M");
  EXPECT_EQ(tfad::RequireMemory({ 512, 512, 2 }, "the volume"), 524288u);
  EXPECT_EQ(ErrorOf({ 512, 512, 3, 2 }),
            "the volume needs 1.5 MiB (512 x 512 x 3 x 2 bytes), more than the memory limit of 1 MiB (the machine's "
            "memory or address-space limit, or TFAD_MEMORY_LIMIT)");
  EXPECT_EQ(ErrorOf({ 1u << 31, 1u << 31, 1u << 31, 2 }).rfind("the volume needs more than 2^64 bytes", 0), 0u);
  EXPECT_EQ(tfad::ByteCountText(std::uint64_t(4.8 * 1024 * 1024 * 1024)), "4.8 GiB");
}
