#include "tfadSelectionDecoding.h"

#include "tfadMemoryLimit.h"
#include "tfadSegments.h"
#include "tfadLifting53.h"
#include "tfadParallel.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <stdexcept>

namespace tfad
{
std::uint64_t
DecodeSelection(const SidecarReader & reader, const LevelSelection & selection, std::int16_t * volume,
                const ProgressCallback & progress)
{
  const std::size_t blocks = selection.levels.size();
  const bool        discards =
    std::find(selection.levels.begin(), selection.levels.end(), Level::Discarded) != selection.levels.end();
  if (discards && selection.standIns.size() != blocks)
  {
    throw std::invalid_argument("a selection that discards blocks needs their stand-in values");
  }
  const std::uint64_t bytes = reader.DecodeVolume(selection.levels, selection.precisions, volume, 0, progress);
  std::vector<std::int16_t> standIn(kBlockVoxels);
  for (std::size_t b = 0; b < blocks && discards; ++b)
  {
    if (selection.levels[b] == Level::Discarded)
    {
      std::fill(standIn.begin(), standIn.end(), selection.standIns[b]);
      reader.Grid().Insert(standIn.data(), b, volume);
    }
  }
  return bytes;
}

namespace
{
/** Whether a block's resident samples hold all that state `to` reads: a level no finer, and the
 *  details of L8 and L16 it keeps at no finer a precision. */
bool
ReducibleFrom(BlockState from, BlockState to)
{
  return from.level != Level::Discarded && Side(to.level) <= Side(from.level) &&
         (!HasPrecisionLayers(to.level) || to.precision <= from.precision);
}

/** Samples at `to` made from resident ones at `from` (ReducibleFrom; both as the volume holds
 *  them, MultiresolutionVolume::RowLength per row): forward lifting gives back the coefficients
 *  read at `from`, exactly for a lossless file; the precision is then lowered as a read at `to`
 *  has it, and the samples synthesised at `to`'s level. */
void
Reduce(const std::int16_t * resident, BlockState from, BlockState to, const LayerShifts & shifts, std::int16_t * out)
{
  BlockCoefficients block{};
  const std::size_t n = Side(from.level), m = Side(to.level);
  const std::size_t in = MultiresolutionVolume::RowLength(from.level), held = MultiresolutionVolume::RowLength(to.level);
  for (std::size_t z = 0; z < n; ++z)
    for (std::size_t y = 0; y < n; ++y)
      for (std::size_t x = 0; x < n; ++x)
        block[(z * kBlockSide + y) * kBlockSide + x] = resident[(z * in + y) * in + x];
  wavelet::ForwardToSamples(block.data(), from.level, Level::L1);
  ApplyPrecision(block, shifts, to.level, to.precision);
  wavelet::InverseToSamples(block.data(), to.level);
  for (std::size_t z = 0; z < m; ++z)
    for (std::size_t y = 0; y < m; ++y)
      for (std::size_t x = 0; x < m; ++x)
        out[(z * held + y) * held + x] =
          static_cast<std::int16_t>(std::clamp(block[(z * kBlockSide + y) * kBlockSide + x], -32768, 32767));
}
} // namespace

namespace
{
/** Where each block's samples go in the new pool, at its selected state; the pool's size in `samples`. */
std::vector<MultiresolutionVolume::Entry>
IndexOf(const LevelSelection & selection, std::size_t blocks, std::uint64_t & samples)
{
  std::vector<MultiresolutionVolume::Entry> index(blocks);
  samples = 0;
  for (std::size_t b = 0; b < blocks; ++b)
  {
    index[b].level = selection.levels[b];
    index[b].precision = selection.precisions.empty() ? kExactPrecision : selection.precisions[b];
    index[b].offset = samples;
    index[b].standIn = selection.standIns.empty() ? 0 : selection.standIns[b];
    samples += MultiresolutionVolume::HeldSamples(selection.levels[b]);
  }
  return index;
}
} // namespace

ResidentUpdate
UpdateMultiresolutionVolume(const SidecarReader & reader, const LevelSelection & selection,
                            MultiresolutionVolume & volume, const ProgressCallback & progress)
{
  const std::size_t blocks = reader.Grid().BlockCount();
  if (selection.levels.size() != blocks)
  {
    throw std::invalid_argument("the selection does not have one level per block of the volume");
  }
  if (!selection.precisions.empty() && selection.precisions.size() != blocks)
  {
    throw std::invalid_argument("the selection does not have one precision per block of the volume");
  }
  if (volume.Grid().BlockCount() != blocks)
  {
    volume = MultiresolutionVolume(reader.Grid());
  }
  std::uint64_t                             samples = 0;
  std::vector<MultiresolutionVolume::Entry> index = IndexOf(selection, blocks, samples);
  RequireMemory({ samples, sizeof(std::int16_t) }, reader.Path() + ": the selected blocks' samples");
  MultiresolutionVolume::SamplePool pool(samples);
  const bool                 exact = reader.Header().IsLossless();
  const auto                 decodes = [&](std::size_t b) {
    const BlockState from = volume.StateOf(b), to{ index[b].level, index[b].precision };
    return to.level != Level::Discarded && to != from && !(exact && ReducibleFrom(from, to));
  };
  {
    // What is read, announced at once: a remote source fetches it in a few requests.
    std::vector<Level>        levels(blocks, Level::Discarded);
    std::vector<std::uint8_t> precisions(blocks, std::uint8_t(kExactPrecision));
    for (std::size_t b = 0; b < blocks; ++b)
    {
      if (decodes(b))
      {
        levels[b] = index[b].level;
        precisions[b] = std::uint8_t(index[b].precision);
      }
    }
    reader.Prefetch(levels, precisions);
  }
  std::atomic<std::size_t>   decoded{ 0 }, reduced{ 0 }, dropped{ 0 }, kept{ 0 };
  std::atomic<std::uint64_t> bytes{ 0 };
  std::atomic<std::size_t>   finished{ 0 };
  ParallelFor(0, blocks, [&](std::size_t b) {
    const BlockState     from = volume.StateOf(b), to{ index[b].level, index[b].precision };
    std::int16_t *       out = pool.data() + index[b].offset;
    const std::int16_t * resident = volume.Samples(b);
    if (to.level == Level::Discarded)
    {
      ++(from.level == Level::Discarded ? kept : dropped);
    }
    else if (to == from)
    {
      std::copy(resident, resident + MultiresolutionVolume::HeldSamples(to.level), out);
      ++kept;
    }
    else if (decodes(b))
    {
      std::array<std::int16_t, kBlockVoxels> decodedSamples;
      bytes += reader.DecodeBlockSamples(b, to.level, decodedSamples.data(), to.precision);
      MultiresolutionVolume::Store(to.level, decodedSamples.data(), out);
      ++decoded;
    }
    else
    {
      Reduce(resident, from, to, reader.Header().layerShifts, out);
      ++reduced;
    }
    if (progress)
    {
      progress(double(++finished) / double(blocks));
    }
  });
  volume.Assign(std::move(index), std::move(pool));
  return { decoded, reduced, dropped, kept, bytes };
}

} // namespace tfad
