#include "tfadPriorityScheme.h"

#include "tfadParallel.h"

#include <algorithm>
#include <cstring>

namespace tfad
{
namespace
{
constexpr std::size_t kL1 = StateIndex({ Level::L1, kExactPrecision });

/** One step along a block's hull: from state `from` to state `to`, gaining `gain` per byte. */
struct HullStep
{
  double       gain;
  std::uint8_t from, to;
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
    steps[k - 1] = { (s[a] - s[b]) / (double(bytes[b]) - double(bytes[a])), a, b };
  }
  return size - 1;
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

LevelSelection
Prioritize(const std::vector<BlockClass> & classes, const std::vector<Significance> & s,
           const std::vector<StateBytes> & bytes, std::uint64_t dataBudget, StateChoice choice,
           const std::vector<bool> & apron)
{
  LevelSelection selection = InitialSelection(classes, bytes, apron);
  // Each step is one 64-bit key: the gain as a float (descending), then block and the step's
  // place on its hull. Sorting plain integers keeps a viewpoint change cheap for 512^3.
  const std::size_t                                  blocks = classes.size();
  std::vector<std::array<HullStep, kReadStateCount>> hulls(blocks);
  std::vector<std::uint8_t>                          counts(blocks, 0);
  ParallelFor(0, blocks, [&](std::size_t b) {
    if (selection.levels[b] != Level::Discarded)
    {
      counts[b] = static_cast<std::uint8_t>(HullSteps(s[b], bytes[b], choice, hulls[b]));
    }
  });
  std::vector<std::uint64_t> keys;
  keys.reserve(4 * blocks);
  for (std::size_t b = 0; b < blocks; ++b)
  {
    for (std::uint64_t k = 0; k < counts[b]; ++k)
    {
      const auto    gain = static_cast<float>(hulls[b][k].gain);
      std::uint32_t bits;
      std::memcpy(&bits, &gain, 4); // positive floats order like their bits
      keys.push_back((std::uint64_t(~bits) << 32) | (std::uint64_t(b) << 3) | k);
    }
  }
  std::sort(keys.begin(), keys.end());
  if (selection.dataBytes > dataBudget)
  {
    selection.budgetMet = false;
  }
  std::vector<bool> stopped(classes.size(), false);
  for (const std::uint64_t key : keys)
  {
    const std::size_t block = (key & 0xFFFFFFFFu) >> 3;
    const HullStep &  step = hulls[block][key & 7u];
    if (stopped[block])
    {
      continue;
    }
    const std::uint64_t cost = bytes[block][step.to] - bytes[block][step.from];
    if (selection.dataBytes + cost > dataBudget)
    {
      stopped[block] = true;
      continue;
    }
    selection.dataBytes -= bytes[block][step.from];
    Apply(selection, block, step.to, bytes[block]);
  }
  selection.Count();
  return selection;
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
Uniform(std::size_t blocks, Level level, const std::vector<StateBytes> & bytes)
{
  LevelSelection selection;
  selection.levels.assign(blocks, level);
  selection.precisions.assign(blocks, kExactPrecision);
  for (std::size_t b = 0; b < blocks; ++b)
  {
    selection.dataBytes += bytes[b][StateIndex({ level, kExactPrecision })];
  }
  selection.Count();
  return selection;
}

} // namespace tfad
