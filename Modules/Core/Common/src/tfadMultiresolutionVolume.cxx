#include "tfadMultiresolutionVolume.h"

#include "tfadParallel.h"

#include <algorithm>
#include <stdexcept>

namespace tfad
{
void
MultiresolutionVolume::Store(Level level, const std::int16_t * samples, std::int16_t * held)
{
  const std::size_t n = Side(level), row = RowLength(level);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t j = 0; j < n; ++j)
    {
      std::copy(samples + (k * n + j) * n, samples + (k * n + j + 1) * n, held + (k * row + j) * row);
    }
}

void
MultiresolutionVolume::Load(Level level, const std::int16_t * held, std::int16_t * samples)
{
  const std::size_t n = Side(level), row = RowLength(level);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t j = 0; j < n; ++j)
    {
      std::copy(held + (k * row + j) * row, held + (k * row + j) * row + n, samples + (k * n + j) * n);
    }
}

bool
MultiresolutionVolume::FillApron(std::size_t block)
{
  constexpr std::size_t row = kBlockSide + 1, last = kBlockSide - 1;
  const auto            counts = m_Grid.BlockCounts();
  const auto            c = m_Grid.BlockCoordinates(block);
  std::int16_t *        held = m_Pool.data() + m_Index[block].offset;
  bool                  complete = true;
  // Apron voxels with the same axes at 16 read the same block after this one (`across`, one bit per axis).
  for (unsigned across = 1; across < 8; ++across)
  {
    std::size_t source = block;
    bool        beyond[3];
    for (std::size_t a = 0, stride = 1; a < 3; stride *= counts[a], ++a)
    {
      const bool crosses = (across >> a) & 1u;
      beyond[a] = crosses && c[a] + 1 == counts[a];
      source += crosses && !beyond[a] ? stride : 0;
    }
    const Entry & from = m_Index[source];
    const bool    stored = from.level == Level::L16 || from.level == Level::L1 || from.level == Level::Discarded;
    complete = complete && stored;
    const std::size_t n[3] = { (across & 1u) ? 1 : kBlockSide, (across & 2u) ? 1 : kBlockSide, (across & 4u) ? 1 : kBlockSide };
    for (std::size_t k = 0; k < n[2]; ++k)
      for (std::size_t j = 0; j < n[1]; ++j)
        for (std::size_t i = 0; i < n[0]; ++i)
        {
          const std::size_t at[3] = { (across & 1u) ? kBlockSide : i, (across & 2u) ? kBlockSide : j,
                                      (across & 4u) ? kBlockSide : k };
          // Where it reads: voxel 0 of the block after this one, or this block's last voxel.
          std::size_t read[3];
          for (std::size_t a = 0; a < 3; ++a)
          {
            read[a] = at[a] < kBlockSide ? at[a] : beyond[a] || !stored ? last : 0;
          }
          std::int16_t value;
          if (!stored || source == block)
          {
            value = held[(read[2] * row + read[1]) * row + read[0]];
          }
          else if (from.level == Level::L16)
          {
            value = m_Pool[from.offset + (read[2] * row + read[1]) * row + read[0]];
          }
          else
          {
            value = from.level == Level::L1 ? m_Pool[from.offset] : from.standIn;
          }
          held[(at[2] * row + at[1]) * row + at[0]] = value;
        }
  }
  return complete;
}

void
MultiresolutionVolume::Assign(std::vector<Entry> index, SamplePool pool)
{
  if (index.size() != m_Grid.BlockCount())
  {
    throw std::invalid_argument("a multiresolution volume's index needs one entry per block");
  }
  m_Index = std::move(index);
  m_Pool = std::move(pool);
  m_Ranges.assign(m_Index.size(), {});
  m_CompleteApron.assign(m_Index.size(), 0);
  constexpr std::size_t chunk = 256;
  // An apron reads only the interiors of other blocks: the blocks fill theirs in parallel.
  ParallelFor(0, (m_Index.size() + chunk - 1) / chunk, [&](std::size_t c) {
    for (std::size_t b = c * chunk; b < std::min(m_Index.size(), (c + 1) * chunk); ++b)
    {
      if (m_Index[b].level == Level::L16)
      {
        m_CompleteApron[b] = FillApron(b) ? 1 : 0;
      }
    }
  });
  m_OctantRanges.assign(m_Index.size(), {});
  ParallelFor(0, (m_Index.size() + chunk - 1) / chunk, [&](std::size_t c) {
    for (std::size_t b = c * chunk; b < std::min(m_Index.size(), (c + 1) * chunk); ++b)
    {
      FindRanges(b);
    }
  });
}

namespace
{
/** The samples along an axis that points of half `half` of a block (its voxels 8 half to
 *  8 half + 8) interpolate from, of `side` samples `spacing` voxels apart: those at and after
 *  the floor of the first point, up to the one after the floor of the last, within the side. */
std::array<std::size_t, 2>
SamplesOfHalf(std::size_t side, std::size_t spacing, std::size_t half)
{
  const std::size_t halfSide = kBlockSide / 2;
  return { std::min(halfSide * half / spacing, side - 1), std::min((halfSide * half + halfSide) / spacing + 1, side - 1) };
}
} // namespace

void
MultiresolutionVolume::FindRanges(std::size_t block)
{
  const std::int16_t * samples = Samples(block);
  if (!samples)
  {
    m_Ranges[block] = { m_Index[block].standIn, m_Index[block].standIn };
    m_OctantRanges[block].fill(m_Ranges[block]);
    return;
  }
  const Level       level = m_Index[block].level;
  const std::size_t row = RowLength(level), spacing = kBlockSide / Side(level);
  const std::size_t side = m_CompleteApron[block] ? kBlockSide + 1 : Side(level); // what the sampler reads
  // Plain min and max (they vectorise; std::minmax_element, which finds positions, does not).
  ValueRange whole{ samples[0], samples[0] };
  for (std::size_t n = 1; n < HeldSamples(level); ++n)
  {
    whole.low = std::min(whole.low, samples[n]);
    whole.high = std::max(whole.high, samples[n]);
  }
  m_Ranges[block] = whole; // what the block holds, its apron included
  for (std::size_t octant = 0; octant < 8; ++octant)
  {
    std::array<std::array<std::size_t, 2>, 3> box;
    for (std::size_t a = 0; a < 3; ++a)
    {
      box[a] = SamplesOfHalf(side, spacing, (octant >> a) & 1);
    }
    ValueRange range{ samples[(box[2][0] * row + box[1][0]) * row + box[0][0]], 0 };
    range.high = range.low;
    for (std::size_t k = box[2][0]; k <= box[2][1]; ++k)
      for (std::size_t j = box[1][0]; j <= box[1][1]; ++j)
        for (std::size_t i = box[0][0]; i <= box[0][1]; ++i)
        {
          range.low = std::min(range.low, samples[(k * row + j) * row + i]);
          range.high = std::max(range.high, samples[(k * row + j) * row + i]);
        }
    m_OctantRanges[block][octant] = range;
  }
}

} // namespace tfad
