#ifndef tfadReadableText_h
#define tfadReadableText_h

#include <cstdint>
#include <string>

namespace tfad
{
/** A count with its noun as a person writes it: "1 thread", "2 threads", "1 series" (with `plural`). */
std::string CountText(std::uint64_t count, const std::string & singular, const std::string & plural = "");

/** A duration as a person writes it, to about three digits: "8.1 ms", "443 ms", "3.43 s", "2 min 39 s". */
std::string DurationText(double seconds);
} // namespace tfad

#endif
