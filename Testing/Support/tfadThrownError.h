#ifndef tfadThrownError_h
#define tfadThrownError_h

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace tfad::test
{
/** The code and message of the TError that `run` throws; none when it throws nothing (a test
 *  failure) or another exception (which propagates, and so fails the test). */
template <typename TError, typename TRun>
std::optional<std::pair<decltype(std::declval<TError>().Code()), std::string>>
ThrownError(TRun && run)
{
  try
  {
    run();
  }
  catch (const TError & e)
  {
    return std::pair{ e.Code(), std::string(e.what()) };
  }
  ADD_FAILURE() << "no exception";
  return std::nullopt;
}

/** Expects `run` to throw a TError with `code` and the message `message`. */
template <typename TError, typename TCode, typename TRun>
void
ExpectError(TRun && run, TCode code, const std::string & message)
{
  const auto thrown = ThrownError<TError>(run);
  ASSERT_TRUE(thrown) << message;
  EXPECT_EQ(int(thrown->first), int(code)) << thrown->second;
  EXPECT_EQ(thrown->second, message);
}

} // namespace tfad::test

#endif
