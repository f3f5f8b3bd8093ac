#ifndef tfadRandom_h
#define tfadRandom_h

#include <cstdint>

namespace tfad
{
/** \brief splitmix64: a tiny, well-mixed generator whose sequence is the same on every platform.
 *
 * Phantoms use it instead of <random>, whose distributions differ between standard libraries.
 */
class Random
{
public:
  explicit Random(std::uint64_t seed)
    : m_State(seed)
  {}

  std::uint64_t Next()
  {
    std::uint64_t z = (m_State += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

  /** Uniform in the open interval (0, 1). */
  double Uniform() { return (static_cast<double>(Next() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }
  double Uniform(double low, double high) { return low + (high - low) * Uniform(); }

private:
  std::uint64_t m_State;
};

} // namespace tfad

#endif
