#include "tfadPriorityScheme.h"

#include <algorithm>
#include <cstring>
#include <cmath>
#include <limits>
#include <queue>

namespace tfad
{
namespace
{
double
Voxels(std::size_t part)
{
  return double(SampleCount(LevelOfPart(part)));
}

/** Eq. 5: the significance gained per voxel added. */
double
RelativeSignificance(const Significance & s, std::size_t from, std::size_t to)
{
  return (s[from] - s[to]) / (Voxels(to) - Voxels(from));
}
} // namespace

void
LevelSelection::Count()
{
  distribution = LevelCounts();
  for (const Level level : levels)
  {
    ++distribution[level];
  }
}

LevelSelection
InitialSelection(const std::vector<BlockClass> & classes, const std::vector<LevelBytes> & bytes)
{
  LevelSelection selection;
  selection.levels.resize(classes.size());
  for (std::size_t b = 0; b < classes.size(); ++b)
  {
    selection.levels[b] = classes[b] == BlockClass::NoContent ? Level::Discarded : Level::L1;
    selection.dataBytes += selection.levels[b] == Level::L1 ? bytes[b][PartIndex(Level::L1)] : 0;
  }
  return selection;
}

LevelSelection
PrioritizeHighQuality(const std::vector<BlockClass> & classes, const std::vector<Significance> & s,
                      const std::vector<LevelBytes> & bytes, std::uint64_t dataBudget)
{
  LevelSelection selection = InitialSelection(classes, bytes);
  struct Entry
  {
    double      gain;
    std::size_t block;
    std::size_t from;
    std::size_t to;
  };
  const auto worse = [](const Entry & a, const Entry & b) {
    return a.gain != b.gain ? a.gain < b.gain : a.block > b.block;
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(worse)> queue(worse);
  const auto queueBest = [&](std::size_t block, std::size_t from) {
    Entry best{ 0, block, from, from };
    for (std::size_t to = from + 1; to < kReadLevelCount; ++to)
    {
      const double gain = RelativeSignificance(s[block], from, to);
      if (gain > best.gain)
      {
        best = { gain, block, from, to };
      }
    }
    if (best.to != from)
    {
      queue.push(best);
    }
  };
  for (std::size_t b = 0; b < classes.size(); ++b)
  {
    if (classes[b] == BlockClass::Varying)
    {
      queueBest(b, 0);
    }
  }
  if (selection.dataBytes > dataBudget)
  {
    selection.budgetMet = false;
  }
  while (!queue.empty())
  {
    const Entry         e = queue.top();
    const std::uint64_t cost = bytes[e.block][e.to] - bytes[e.block][e.from];
    if (selection.dataBytes + cost > dataBudget)
    {
      break;
    }
    queue.pop();
    selection.dataBytes += cost;
    selection.levels[e.block] = LevelOfPart(e.to);
    queueBest(e.block, e.to);
  }
  selection.Count();
  return selection;
}

LevelSelection
PrioritizeFast(const std::vector<BlockClass> & classes, const std::vector<Significance> & s,
               const std::vector<LevelBytes> & bytes, std::uint64_t dataBudget)
{
  LevelSelection selection = InitialSelection(classes, bytes);
  // Each transition is one 64-bit key: the gain as a float (descending), then block and the
  // transition's place in its block's list (1->4 before 4->8 on ties). Sorting plain integers
  // keeps a viewpoint change cheap with six transitions for every block of a 512^3 volume.
  struct Move
  {
    std::uint8_t from, to;
  };
  constexpr std::array<Move, 6> kMoves{ Move{ 0, 2 }, Move{ 0, 3 }, Move{ 0, 4 }, Move{ 2, 3 }, Move{ 2, 4 }, Move{ 3, 4 } };
  std::vector<std::uint64_t>    keys;
  keys.reserve(6 * classes.size());
  const auto below = [](double value) { return std::nextafter(value, -std::numeric_limits<double>::infinity()); };
  for (std::size_t b = 0; b < classes.size(); ++b)
  {
    if (classes[b] != BlockClass::Varying)
    {
      continue;
    }
    const auto   ds = [&](std::size_t from, std::size_t to) { return RelativeSignificance(s[b], from, to); };
    const double d14 = ds(0, 2), d18 = ds(0, 3), d116 = ds(0, 4);
    const double d48 = std::min(ds(2, 3), below(d14));
    const double d416 = std::min(ds(2, 4), below(d14));
    const double d816 = std::min(ds(3, 4), below(std::max(d18, d48)));
    const std::array<double, 6> gains{ d14, d18, d116, d48, d416, d816 };
    for (std::uint64_t order = 0; order < 6; ++order)
    {
      const auto gain = static_cast<float>(gains[order]);
      if (gain > 0)
      {
        std::uint32_t bits;
        std::memcpy(&bits, &gain, 4); // positive floats order like their bits
        keys.push_back((std::uint64_t(~bits) << 32) | (std::uint64_t(b) << 3) | order);
      }
    }
  }
  std::sort(keys.begin(), keys.end());
  if (selection.dataBytes > dataBudget)
  {
    selection.budgetMet = false;
  }
  for (const std::uint64_t key : keys)
  {
    const std::size_t block = (key & 0xFFFFFFFFu) >> 3;
    const Move        move = kMoves[key & 7u];
    if (selection.levels[block] != LevelOfPart(move.from))
    {
      continue;
    }
    const std::uint64_t cost = bytes[block][move.to] - bytes[block][move.from];
    if (selection.dataBytes + cost > dataBudget)
    {
      break;
    }
    selection.dataBytes += cost;
    selection.levels[block] = LevelOfPart(move.to);
  }
  selection.Count();
  return selection;
}

LevelSelection
VirtuallyLossless(const std::vector<BlockClass> & classes, const std::vector<Significance> & s,
                  const std::vector<LevelBytes> & bytes)
{
  LevelSelection selection = InitialSelection(classes, bytes);
  for (std::size_t b = 0; b < classes.size(); ++b)
  {
    if (classes[b] == BlockClass::Varying && std::any_of(s[b].begin(), s[b].end(), [](double v) { return v > 0; }))
    {
      selection.dataBytes += bytes[b][PartIndex(Level::L16)] - bytes[b][PartIndex(Level::L1)];
      selection.levels[b] = Level::L16;
    }
  }
  selection.Count();
  return selection;
}

LevelSelection
Uniform(std::size_t blocks, Level level, const std::vector<LevelBytes> & bytes)
{
  LevelSelection selection;
  selection.levels.assign(blocks, level);
  for (std::size_t b = 0; b < blocks; ++b)
  {
    selection.dataBytes += bytes[b][PartIndex(level)];
  }
  selection.Count();
  return selection;
}

} // namespace tfad
