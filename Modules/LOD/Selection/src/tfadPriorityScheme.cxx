#include "tfadPriorityScheme.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace tfad
{
namespace
{
constexpr std::array<std::uint8_t, 5> kLevel{ 1, 2, 4, 8, 16 };

double
Voxels(std::size_t part)
{
  const double side = kLevel[part];
  return side * side * side;
}

/** Eq. 5: the significance gained per voxel added. */
double
RelativeSignificance(const Significance & s, std::size_t from, std::size_t to)
{
  return (s[from] - s[to]) / (Voxels(to) - Voxels(from));
}

std::size_t
PartOf(std::uint8_t level)
{
  return std::size_t(std::find(kLevel.begin(), kLevel.end(), level) - kLevel.begin());
}
} // namespace

void
LevelSelection::Count()
{
  distribution.fill(0);
  for (std::uint8_t level : levels)
  {
    distribution[level == 0 ? 5 : 4 - PartOf(level)] += 1;
  }
}

LevelSelection
InitialSelection(const std::vector<BlockClass> & classes, const std::vector<LevelBytes> & bytes)
{
  LevelSelection selection;
  selection.levels.resize(classes.size());
  for (std::size_t b = 0; b < classes.size(); ++b)
  {
    selection.levels[b] = classes[b] == BlockClass::NoContent ? 0 : 1;
    selection.dataBytes += selection.levels[b] ? bytes[b][0] : 0;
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
    for (std::size_t to = from + 1; to < 5; ++to)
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
    selection.levels[e.block] = kLevel[e.to];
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
  struct Transition // 16 bytes: the sort moves many of these
  {
    double        gain;
    std::uint32_t block;
    std::uint8_t  from;
    std::uint8_t  to;
    std::uint8_t  order; ///< position in the block's list: ties keep 1->4 before 4->8
  };
  std::vector<Transition> transitions;
  transitions.reserve(6 * classes.size());
  const auto              below = [](double value) { return std::nextafter(value, -std::numeric_limits<double>::infinity()); };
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
    const auto                      id = static_cast<std::uint32_t>(b);
    const std::array<Transition, 6> all{ Transition{ d14, id, 0, 2, 0 },  Transition{ d18, id, 0, 3, 1 },
                                         Transition{ d116, id, 0, 4, 2 }, Transition{ d48, id, 2, 3, 3 },
                                         Transition{ d416, id, 2, 4, 4 }, Transition{ d816, id, 3, 4, 5 } };
    for (const Transition & t : all)
    {
      if (t.gain > 0)
      {
        transitions.push_back(t);
      }
    }
  }
  std::sort(transitions.begin(), transitions.end(), [](const Transition & a, const Transition & b) {
    if (a.gain != b.gain)
      return a.gain > b.gain;
    if (a.block != b.block)
      return a.block < b.block;
    return a.order < b.order;
  });
  if (selection.dataBytes > dataBudget)
  {
    selection.budgetMet = false;
  }
  for (const Transition & t : transitions)
  {
    if (PartOf(selection.levels[t.block]) != t.from)
    {
      continue;
    }
    const std::uint64_t cost = bytes[t.block][t.to] - bytes[t.block][t.from];
    if (selection.dataBytes + cost > dataBudget)
    {
      break;
    }
    selection.dataBytes += cost;
    selection.levels[t.block] = kLevel[t.to];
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
      selection.dataBytes += bytes[b][4] - bytes[b][0];
      selection.levels[b] = 16;
    }
  }
  selection.Count();
  return selection;
}

LevelSelection
Uniform(std::size_t blocks, std::uint8_t level, const std::vector<LevelBytes> & bytes)
{
  LevelSelection selection;
  selection.levels.assign(blocks, level);
  for (std::size_t b = 0; b < blocks; ++b)
  {
    selection.dataBytes += bytes[b][PartOf(level)];
  }
  selection.Count();
  return selection;
}

} // namespace tfad
