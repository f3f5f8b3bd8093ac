// libFuzzer target: the input describes a structured volume - size, value range, signedness,
// a smooth base (constant, ramp or spheres), noise and padding, then raw voxels written over it -
// so that small inputs give CT-like blocks instead of zeros. Compressed and decoded in memory:
// every voxel must come back, and blocks must decode at every read state; otherwise abort.
#include "tfadByteSource.h"
#include "tfadParallel.h"
#include "tfadSidecarReader.h"
#include "tfadSidecarWriter.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <random>

namespace
{
/** Reads the description bytes in order; zeros once they run out. */
class Cursor
{
public:
  Cursor(const std::uint8_t * data, std::size_t size)
    : m_Data(data)
    , m_Size(size)
  {}
  std::uint8_t Next() { return m_Used < m_Size ? m_Data[m_Used++] : 0; }
  const std::uint8_t * Rest() const { return m_Data + m_Used; }
  std::size_t          RestSize() const { return m_Size - std::min(m_Used, m_Size); }

private:
  const std::uint8_t * m_Data;
  std::size_t          m_Size;
  std::size_t          m_Used = 0;
};
} // namespace

extern "C" int
LLVMFuzzerInitialize(int *, char ***)
{
  tfad::SetThreadCount(1); // a thread pool under ASan costs more than the small inputs' work
  return 0;
}

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t * data, std::size_t size)
{
  Cursor                  in(data, size);
  tfad::VolumeDescription volume;
  volume.geometry.size = { std::size_t(in.Next() % 40) + 1, std::size_t(in.Next() % 34) + 1,
                           std::size_t(in.Next() % 20) + 1 };
  tfad::StoredValueEncoding & e = volume.encoding;
  e.bitsStored = 1 + in.Next() % 16;
  e.highBit = e.bitsStored - 1;
  e.isSigned = (in.Next() & 1) != 0 || e.bitsStored == 16;
  const int    low = e.SmallestStoredValue(), high = e.LargestStoredValue();
  const int    base = in.Next() % 3;
  const double noise = double(in.Next()) / 255.0 * double(high - low) * 0.05;
  const bool   padded = (in.Next() & 1) != 0;
  if (padded)
  {
    e.paddingValue = low;
  }
  std::mt19937                   random(in.Next());
  std::normal_distribution<double> gauss(0.0, 1.0);
  const auto &                   s = volume.geometry.size;
  const std::size_t              count = volume.geometry.VoxelCount();
  std::vector<std::int16_t>      voxels(count);
  for (std::size_t n = 0; n < count; ++n)
  {
    const double x = double(n % s[0]) / double(s[0]), y = double(n / s[0] % s[1]) / double(s[1]),
                 z = double(n / (s[0] * s[1])) / double(s[2]);
    const double r = std::hypot(x - 0.5, y - 0.5, z - 0.5);
    const double shape = base == 0 ? 0.5 : base == 1 ? (x + y + z) / 3 : (r < 0.3 ? 0.8 : r < 0.45 ? 0.4 : 0.1);
    double       value = double(low) + shape * double(high - low) + noise * gauss(random);
    if (padded && r > 0.5)
    {
      value = low;
    }
    voxels[n] = static_cast<std::int16_t>(std::clamp(std::lround(value), long(low), long(high)));
  }
  // The rest of the input overwrites voxels (clamped into the range), for edge cases the
  // generator does not make.
  const std::size_t raw = std::min(in.RestSize() / 2, count);
  for (std::size_t n = 0; n < raw; ++n)
  {
    std::int16_t value;
    std::memcpy(&value, in.Rest() + 2 * n, 2);
    voxels[(n * 7919) % count] = static_cast<std::int16_t>(std::clamp(int(value), low, high));
  }

  std::vector<std::uint8_t> bytes;
  tfad::CompressVolumeToMemory(voxels.data(), volume, {}, bytes);
  const tfad::SidecarReader reader(tfad::MakeMemorySource(std::move(bytes), "fuzz.tfad"));
  std::vector<std::int16_t> decoded(count);
  reader.DecodeVolume(tfad::Level::L16, decoded.data());
  if (decoded != voxels)
  {
    std::abort();
  }
  // Every read state of the first and the last block (the last is the most cut by the edges).
  std::array<std::array<std::int16_t, tfad::kBlockVoxels>, tfad::kReadStateCount> states;
  reader.DecodeBlockStates(0, states);
  reader.DecodeBlockStates(reader.Grid().BlockCount() - 1, states);
  return 0;
}
