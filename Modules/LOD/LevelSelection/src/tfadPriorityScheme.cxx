#include "tfadPriorityScheme.h"

#include "tfadParallel.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace tfad
{
namespace
{
constexpr std::size_t kL1 = StateIndex({ Level::L1, kExactPrecision });
/** Blocks a selection can rank: 25 bits of a sort key. */
constexpr std::size_t kMaxBlocks = std::size_t(1) << 25;

/** One step along a block's hull: to state `to` from the one before, gaining `gain` per byte. */
struct HullStep
{
  double       gain;
  std::uint8_t to;
};

/** \brief The steps of a block's lower convex hull of (bytes, s) from L1, gains falling.
 *
 * Among states of equal bytes only the least s counts (the coarser on ties); a state that
 * costs more without lowering s is never worth its bytes.
 */
std::size_t
HullSteps(const Significance & s, const StateBytes & bytes, StateChoice choice, std::array<HullStep, kReadStateCount> & steps)
{
  std::array<std::uint8_t, kReadStateCount> order{};
  std::size_t                               count = 0;
  for (std::size_t n = 0; n < kReadStateCount; ++n)
  {
    if (choice.Allows(n))
    {
      order[count++] = static_cast<std::uint8_t>(n);
    }
  }
  // Insertion sort: nine states, and std::stable_sort would allocate for every block.
  const auto before = [&](std::uint8_t a, std::uint8_t b) { return bytes[a] != bytes[b] ? bytes[a] < bytes[b] : s[a] < s[b]; };
  for (std::size_t k = 1; k < count; ++k)
  {
    for (std::size_t j = k; j > 0 && before(order[j], order[j - 1]); --j)
    {
      std::swap(order[j], order[j - 1]);
    }
  }
  // Keep the points that lower s, starting at L1 (the lowest bytes of every read state).
  std::array<std::uint8_t, kReadStateCount> hull{};
  std::size_t                               size = 0;
  hull[size++] = kL1;
  for (std::size_t k = 0; k < count; ++k)
  {
    const std::uint8_t n = order[k];
    if (bytes[n] <= bytes[hull[size - 1]] || s[n] >= s[hull[size - 1]])
    {
      continue;
    }
    // Drop hull points that lie on or above the chord to the new point.
    while (size >= 2)
    {
      const std::uint8_t a = hull[size - 2], b = hull[size - 1];
      const double       cross = (double(bytes[b]) - double(bytes[a])) * (s[n] - s[a]) -
                           (s[b] - s[a]) * (double(bytes[n]) - double(bytes[a]));
      if (cross > 0)
      {
        break;
      }
      --size;
    }
    hull[size++] = n;
  }
  for (std::size_t k = 1; k < size; ++k)
  {
    const std::uint8_t a = hull[k - 1], b = hull[k];
    steps[k - 1] = { (s[a] - s[b]) / (double(bytes[b]) - double(bytes[a])), b };
  }
  return size - 1;
}

/** \brief Sorts keys that come in ascending order of their lower 32 bits into ascending order.
 *
 * A stable sort by the upper 32 bits then orders them completely: an LSD radix sort, three
 * passes of 11 bits through `buffer` (std::sort took a quarter of a viewpoint change).
 */
void
SortByUpperHalf(std::vector<std::uint64_t> & keys, std::vector<std::uint64_t> & buffer)
{
  constexpr unsigned    kDigitBits = 11;
  constexpr std::size_t kBuckets = std::size_t(1) << kDigitBits;
  buffer.resize(keys.size());
  for (unsigned shift = 32; shift < 64; shift += kDigitBits)
  {
    std::array<std::size_t, kBuckets> next{};
    for (const std::uint64_t key : keys)
    {
      ++next[(key >> shift) & (kBuckets - 1)];
    }
    std::size_t first = 0;
    for (std::size_t & count : next)
    {
      first += std::exchange(count, first);
    }
    for (const std::uint64_t key : keys)
    {
      buffer[next[(key >> shift) & (kBuckets - 1)]++] = key;
    }
    keys.swap(buffer);
  }
}

/** Sets `block` to `state` and counts its bytes. */
void
Apply(LevelSelection & selection, std::size_t block, std::size_t state, const StateBytes & bytes)
{
  selection.Set(block, kReadStates[state]);
  selection.dataBytes += bytes[state];
}
} // namespace

std::size_t
LevelSelection::ReducedPrecisionCount() const
{
  std::size_t count = 0;
  for (std::size_t b = 0; b < levels.size(); ++b)
  {
    count += HasPrecisionLayers(levels[b]) && precisions[b] != kExactPrecision;
  }
  return count;
}

void
LevelSelection::Count()
{
  distribution = LevelCounts();
  for (const Level level : levels)
  {
    ++distribution[level];
  }
}

std::vector<bool>
InterpolationApron(const BlockGrid & grid, const std::vector<BlockClass> & classes)
{
  const auto &      counts = grid.BlockCounts();
  std::vector<bool> apron(classes.size(), false);
  for (std::size_t b = 0; b < classes.size(); ++b)
  {
    if (classes[b] == BlockClass::NoContent)
    {
      continue;
    }
    const auto c = grid.BlockCoordinates(b);
    for (std::size_t z = c[2] ? c[2] - 1 : 0; z <= std::min(c[2] + 1, counts[2] - 1); ++z)
      for (std::size_t y = c[1] ? c[1] - 1 : 0; y <= std::min(c[1] + 1, counts[1] - 1); ++y)
        for (std::size_t x = c[0] ? c[0] - 1 : 0; x <= std::min(c[0] + 1, counts[0] - 1); ++x)
        {
          const std::size_t n = (z * counts[1] + y) * counts[0] + x;
          apron[n] = apron[n] || classes[n] == BlockClass::NoContent;
        }
  }
  return apron;
}

LevelSelection
InitialSelection(const std::vector<BlockClass> & classes, const std::vector<StateBytes> & bytes,
                 const std::vector<bool> & apron)
{
  LevelSelection selection;
  selection.levels.assign(classes.size(), Level::Discarded);
  selection.precisions.assign(classes.size(), kExactPrecision);
  for (std::size_t b = 0; b < classes.size(); ++b)
  {
    if (classes[b] != BlockClass::NoContent || (!apron.empty() && apron[b]))
    {
      Apply(selection, b, kL1, bytes[b]);
    }
  }
  selection.Count();
  return selection;
}

BlockHulls
Hulls(const std::vector<Significance> & s, const std::vector<StateBytes> & bytes, StateChoice choice)
{
  const std::size_t blocks = s.size();
  BlockHulls        hulls;
  hulls.first.assign(blocks + 1, 0);
  ParallelFor(0, blocks, [&](std::size_t b) {
    std::array<HullStep, kReadStateCount> steps{};
    hulls.first[b + 1] = static_cast<std::uint32_t>(HullSteps(s[b], bytes[b], choice, steps));
  });
  for (std::size_t b = 0; b < blocks; ++b)
  {
    hulls.first[b + 1] += hulls.first[b];
  }
  hulls.gains.resize(hulls.first[blocks]);
  hulls.states.resize(hulls.first[blocks]);
  ParallelFor(0, blocks, [&](std::size_t b) {
    std::array<HullStep, kReadStateCount> steps{};
    const std::size_t                     count = HullSteps(s[b], bytes[b], choice, steps);
    for (std::size_t k = 0; k < count; ++k)
    {
      hulls.gains[hulls.first[b] + k] = steps[k].gain;
      hulls.states[hulls.first[b] + k] = steps[k].to;
    }
  });
  return hulls;
}

LevelSelection
Prioritize(const std::vector<BlockClass> & classes, const BlockHulls & hulls, const std::vector<float> & weights,
           const std::vector<StateBytes> & bytes, std::uint64_t dataBudget, const std::vector<bool> & apron,
           QueueWorkspace * workspace)
{
  LevelSelection selection = InitialSelection(classes, bytes, apron);
  // Each step is one self-contained 64-bit key: the weighted gain as a float (descending), the
  // block, the step's place on its hull and the state it reaches. Sorting plain integers, with
  // nothing else to look up, keeps a viewpoint change cheap for 512^3.
  const std::size_t blocks = classes.size();
  if (blocks > kMaxBlocks)
  {
    throw std::length_error("LOD selection: more than 2^25 blocks");
  }
  QueueWorkspace               local;
  QueueWorkspace &             work = workspace ? *workspace : local;
  std::vector<std::uint64_t> & keys = work.keys;
  keys.resize(hulls.gains.size());
  ParallelFor(0, blocks, [&](std::size_t b) {
    const double weight = weights.empty() ? 1.0 : double(weights[b]);
    for (std::uint64_t n = hulls.first[b], k = 0; n < hulls.first[b + 1]; ++n, ++k)
    {
      const auto    gain = static_cast<float>(hulls.gains[n] * weight);
      std::uint32_t bits;
      std::memcpy(&bits, &gain, 4); // positive floats order like their bits
      keys[n] = gain > 0 && selection.levels[b] != Level::Discarded
                  ? (std::uint64_t(~bits) << 32) | (std::uint64_t(b) << 7) | (k << 4) | hulls.states[n]
                  : ~std::uint64_t(0); // no gain (occluded) or not read: never applied
    }
  });
  keys.erase(std::remove(keys.begin(), keys.end(), ~std::uint64_t(0)), keys.end());
  SortByUpperHalf(keys, work.buffer); // the keys were made in block and hull order
  if (selection.dataBytes > dataBudget)
  {
    selection.budgetMet = false;
  }
  std::vector<bool> stopped(blocks, false);
  for (const std::uint64_t key : keys)
  {
    const std::size_t block = (key & 0xFFFFFFFFu) >> 7, to = key & 15u;
    if (stopped[block])
    {
      continue;
    }
    // The block's steps come in hull order, so it stands where its previous step left it.
    const std::size_t   from = StateIndex(selection.StateOf(block));
    const std::uint64_t cost = bytes[block][to] - bytes[block][from];
    if (selection.dataBytes + cost > dataBudget)
    {
      stopped[block] = true;
      continue;
    }
    selection.dataBytes -= bytes[block][from];
    Apply(selection, block, to, bytes[block]);
  }
  selection.Count();
  return selection;
}

LevelSelection
Prioritize(const std::vector<BlockClass> & classes, const std::vector<Significance> & s,
           const std::vector<StateBytes> & bytes, std::uint64_t dataBudget, StateChoice choice,
           const std::vector<bool> & apron)
{
  return Prioritize(classes, Hulls(s, bytes, choice), {}, bytes, dataBudget, apron);
}

LevelSelection
VirtuallyLossless(const std::vector<BlockClass> & classes, const std::vector<Significance> & peak,
                  const std::vector<StateBytes> & bytes, double threshold, StateChoice choice,
                  const std::vector<bool> & apron)
{
  LevelSelection selection = InitialSelection(classes, bytes, apron);
  for (std::size_t b = 0; b < classes.size(); ++b)
  {
    if (selection.levels[b] == Level::Discarded)
    {
      continue;
    }
    std::size_t best = kFullState; // peak 0: always within the threshold
    for (std::size_t n = kReadStateCount; n-- > 0;)
    {
      if (choice.Allows(n) && peak[b][n] <= threshold && bytes[b][n] <= bytes[b][best])
      {
        best = n; // the coarser of equally many bytes
      }
    }
    selection.dataBytes -= bytes[b][kL1];
    Apply(selection, b, best, bytes[b]);
  }
  selection.Count();
  return selection;
}

LevelSelection
Uniform(std::size_t blocks, Level level, const std::vector<StateBytes> & bytes, const std::vector<bool> & shown)
{
  LevelSelection selection;
  selection.levels.assign(blocks, level);
  selection.precisions.assign(blocks, kExactPrecision);
  for (std::size_t b = 0; b < blocks; ++b)
  {
    if (!shown.empty() && !shown[b])
    {
      selection.levels[b] = Level::Discarded;
      continue;
    }
    selection.dataBytes += bytes[b][StateIndex({ level, kExactPrecision })];
  }
  selection.Count();
  return selection;
}

} // namespace tfad
