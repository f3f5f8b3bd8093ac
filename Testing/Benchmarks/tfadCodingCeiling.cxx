// What context modelling could gain on the codec's transform, and what the transform costs
// (docs/Codec.md, "Where the lossless ratio is lost"). For each volume: the ideal code length
// of the 5/3 block coefficients (the entropy of their symbols in their contexts, so no coder
// loss, no tables, meta-data or framing) under the codec's contexts and under richer ones,
// one of which sees the neighbours no decoder has yet; then one generic model on three
// transforms: the codec's, the codec's without z levels, and whole slices as OpenJPEG codes them.
// A measurement, not a benchmark: the figures are deterministic.
//
//   tfadCodingCeiling [--volumes=philips-s2010,philips-tilt-s3010,abdomen,chest,heart]
#include "tfadBenchmarkVolumes.h"
#include "tfadBlockCoder.h"
#include "tfadBlockGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>

namespace
{
using tfad::kBlockSide;
using tfad::kBlockVoxels;

/** The codec's value alphabet without its zero runs: -15..15 directly, larger magnitudes as a
 *  bit-length category and that many raw bits (sign and the bits below the leading one). */
constexpr unsigned kSymbols = 31 + 20;

unsigned
SymbolOf(std::int32_t value, unsigned & rawBits)
{
  const std::uint32_t magnitude = std::uint32_t(std::abs(value));
  if (magnitude <= 15)
  {
    rawBits = 0;
    return unsigned(value + 15);
  }
  rawBits = 32u - unsigned(__builtin_clz(magnitude));
  return 31 + rawBits - 5;
}

/** Classes of a neighbourhood's mean magnitude in half octaves (0 for below 0.35). */
unsigned
HalfOctave(double mean, unsigned classes)
{
  if (mean < 0.35)
  {
    return 0;
  }
  const auto c = unsigned(std::floor(2 * std::log2(mean / 0.35))) + 1;
  return std::min(c, classes - 1);
}

/** Symbol counts per context; the ideal static code length of what was added. */
class ContextStatistics
{
public:
  explicit ContextStatistics(std::size_t contexts)
    : m_Counts(contexts * kSymbols, 0.0)
  {}
  void Add(std::size_t context, std::int32_t value)
  {
    unsigned raw;
    m_Counts[context * kSymbols + SymbolOf(value, raw)] += 1;
    m_RawBits += raw;
  }
  double Bits() const
  {
    double bits = m_RawBits;
    for (std::size_t c = 0; c < m_Counts.size(); c += kSymbols)
    {
      double total = 0;
      for (unsigned s = 0; s < kSymbols; ++s)
      {
        total += m_Counts[c + s];
      }
      for (unsigned s = 0; s < kSymbols; ++s)
      {
        bits -= m_Counts[c + s] > 0 ? m_Counts[c + s] * std::log2(m_Counts[c + s] / total) : 0.0;
      }
    }
    return bits;
  }
  const std::vector<double> & Counts() const { return m_Counts; }

private:
  std::vector<double> m_Counts;
  double              m_RawBits = 0;
};

/** A coefficient of a block part: where it is, its subband (1..7) and its offsets inside it. */
struct Coefficient
{
  const tfad::coefficients::ScanEntry * entry;
  unsigned                              subband;
  std::size_t                           lx, ly, lz, k; ///< offsets in the subband, its side
};

std::vector<Coefficient>
PartCoefficients(std::size_t part)
{
  std::vector<Coefficient> out;
  const std::size_t        k = tfad::Side(tfad::LevelOfPart(part)) / 2;
  for (const auto & entry : tfad::PartCodingScan(part))
  {
    const std::size_t x = entry.position % kBlockSide, y = (entry.position / kBlockSide) % kBlockSide,
                      z = entry.position / (kBlockSide * kBlockSide);
    out.push_back({ &entry, unsigned(x >= k) + 2u * unsigned(y >= k) + 4u * unsigned(z >= k), x % k, y % k, z % k, k });
  }
  return out;
}

/** A context model on the codec's blocks: contexts per part, and the context of a coefficient. */
struct BlockModel
{
  const char *                                                          name;
  std::size_t                                                           contexts;
  std::function<std::size_t(const std::int32_t *, const Coefficient &)> context;
};

/** Magnitude of the coefficient at offset (dx, dy, dz) from c in its subband; 0 outside it. */
std::int32_t
Neighbour(const std::int32_t * block, const Coefficient & c, int dx, int dy, int dz)
{
  const long x = long(c.lx) + dx, y = long(c.ly) + dy, z = long(c.lz) + dz, k = long(c.k);
  if (x < 0 || y < 0 || z < 0 || x >= k || y >= k || z >= k)
  {
    return 0;
  }
  return std::abs(block[c.entry->position + dx + dy * long(kBlockSide) + dz * long(kBlockSide * kBlockSide)]);
}

std::vector<BlockModel>
BlockModels()
{
  using tfad::coefficients::kMagnitudeContexts;
  std::vector<BlockModel> models;
  models.push_back({ "the codec's contexts (36 a part)", tfad::coefficients::kValueContexts,
                     [](const std::int32_t * b, const Coefficient & c) { return std::size_t(tfad::coefficients::Context(b, *c.entry)); } });
  models.push_back({ "the same with the left neighbour", tfad::coefficients::kValueContexts,
                     [](const std::int32_t * b, const Coefficient & c) {
                       const auto & e = *c.entry;
                       const auto   sum = std::uint32_t(2 * (std::abs(b[e.up]) + std::abs(b[e.back]) + Neighbour(b, c, -1, 0, 0)) +
                                                      std::abs(b[e.upLeft]) + std::abs(b[e.upRight]) + std::abs(b[e.parent]));
                       const unsigned length = sum ? 32u - unsigned(__builtin_clz(sum)) : 0u;
                       return std::size_t(e.contextBase + std::min(length, kMagnitudeContexts - 1));
                     } });
  models.push_back({ "a table a subband, half-octave classes", 7 * 24, [](const std::int32_t * b, const Coefficient & c) {
                      const auto & e = *c.entry;
                      const double sum = 2.0 * (std::abs(b[e.up]) + std::abs(b[e.back])) + std::abs(b[e.upLeft]) +
                                         std::abs(b[e.upRight]) + std::abs(b[e.parent]);
                      return (c.subband - 1) * 24 + HalfOctave(sum / 7, 24);
                    } });
  // Not causal: the mean magnitude of all 26 neighbours in the subband, the parent and the
  // co-located coefficients of the level's other subbands. No decoder knows these; a context
  // model that estimates a coefficient's scale from its neighbours cannot do better than this.
  models.push_back({ "oracle: every neighbour (not causal)", 7 * 32, [](const std::int32_t * b, const Coefficient & c) {
                      double   sum = std::abs(b[c.entry->parent]);
                      unsigned count = c.entry->parent != tfad::coefficients::kNoNeighbour;
                      for (int dz = -1; dz <= 1; ++dz)
                        for (int dy = -1; dy <= 1; ++dy)
                          for (int dx = -1; dx <= 1; ++dx)
                          {
                            const long x = long(c.lx) + dx, y = long(c.ly) + dy, z = long(c.lz) + dz;
                            if ((dx | dy | dz) != 0 && x >= 0 && y >= 0 && z >= 0 && x < long(c.k) && y < long(c.k) && z < long(c.k))
                            {
                              sum += Neighbour(b, c, dx, dy, dz);
                              ++count;
                            }
                          }
                      const std::size_t corner[2] = { 0, c.k }; // subbands start at 0 or k along each axis
                      for (unsigned s = 1; s < 8; ++s)
                      {
                        if (s != c.subband)
                        {
                          sum += std::abs(b[(corner[s >> 2] + c.lz) * kBlockSide * kBlockSide +
                                            (corner[(s >> 1) & 1] + c.ly) * kBlockSide + corner[s & 1] + c.lx]);
                          ++count;
                        }
                      }
                      return (c.subband - 1) * 32 + HalfOctave(sum / count, 32);
                    } });
  return models;
}

/** The codec's transform of every block (BlockGrid's edge replication), the extra zero slot included. */
std::vector<std::int32_t>
CodecCoefficients(const tfad::benchmarks::BenchmarkVolume & v, const tfad::BlockGrid & grid)
{
  std::vector<std::int32_t> all(grid.BlockCount() * (kBlockVoxels + 1), 0);
  for (std::size_t b = 0; b < grid.BlockCount(); ++b)
  {
    std::int32_t * block = all.data() + b * (kBlockVoxels + 1);
    grid.Extract(v.voxels.data(), b, block);
    tfad::wavelet::Forward53(block);
  }
  return all;
}

/** Static code length of a model, and the code length when each block adapts the volume's tables (weight 24) to itself. */
std::pair<double, double>
CodeLengths(const BlockModel & model, const std::vector<std::int32_t> & all, std::size_t blocks)
{
  std::vector<std::vector<Coefficient>> parts;
  for (std::size_t part = 1; part < tfad::kReadLevelCount; ++part)
  {
    parts.push_back(PartCoefficients(part));
  }
  std::vector<ContextStatistics> statistics(parts.size(), ContextStatistics(model.contexts));
  for (std::size_t b = 0; b < blocks; ++b)
  {
    const std::int32_t * block = all.data() + b * (kBlockVoxels + 1);
    for (std::size_t p = 0; p < parts.size(); ++p)
    {
      for (const Coefficient & c : parts[p])
      {
        statistics[p].Add(model.context(block, c), block[c.entry->position]);
      }
    }
  }
  double staticBits = 0, adaptiveBits = 0;
  constexpr double priorWeight = 24;
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    staticBits += statistics[p].Bits();
    std::vector<double> prior = statistics[p].Counts();
    for (std::size_t c = 0; c < prior.size(); c += kSymbols)
    {
      double total = 0;
      for (unsigned s = 0; s < kSymbols; ++s)
      {
        total += prior[c + s];
      }
      for (unsigned s = 0; s < kSymbols; ++s)
      {
        prior[c + s] = priorWeight * (prior[c + s] + 0.02) / (total + 0.02 * kSymbols);
      }
    }
    for (std::size_t b = 0; b < blocks; ++b)
    {
      const std::int32_t * block = all.data() + b * (kBlockVoxels + 1);
      std::vector<double>  counts = prior, totals(model.contexts, priorWeight);
      for (const Coefficient & c : parts[p])
      {
        const std::size_t context = model.context(block, c);
        unsigned          raw;
        const unsigned    symbol = SymbolOf(block[c.entry->position], raw);
        adaptiveBits += raw - std::log2(counts[context * kSymbols + symbol] / totals[context]);
        counts[context * kSymbols + symbol] += 1;
        totals[context] += 1;
      }
    }
  }
  return { staticBits, adaptiveBits };
}

/** A subband of a transformed array: origin, extent, and its place among the bands. */
struct Band
{
  std::array<std::size_t, 3> origin, extent;
  std::size_t                key;
};

/** The 5/3 lifting of JPEG 2000 on one line of n values (n even), low-pass half first. */
void
LiftLine(std::int32_t * p, std::size_t n, std::size_t stride, std::vector<std::int32_t> & scratch)
{
  scratch.resize(n);
  const auto x = [&](std::size_t i) { return p[std::min(i, 2 * (n - 1) - i) * stride]; }; // symmetric at the end
  const std::size_t half = n / 2;
  for (std::size_t i = 0; i < half; ++i)
  {
    scratch[half + i] = x(2 * i + 1) - ((x(2 * i) + x(2 * i + 2)) >> 1);
  }
  for (std::size_t i = 0; i < half; ++i)
  {
    scratch[i] = x(2 * i) + ((scratch[half + (i > 0 ? i - 1 : 0)] + scratch[half + i] + 2) >> 2);
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    p[i * stride] = scratch[i];
  }
}

/** Forward 5/3 of an array (x fastest) with a number of levels per axis; returns its subbands. */
std::vector<Band>
Transform(std::int32_t * a, const std::array<std::size_t, 3> & size, const std::array<std::size_t, 3> & levels)
{
  std::vector<Band>          bands;
  std::array<std::size_t, 3> low = size;
  std::vector<std::int32_t>  scratch;
  const std::size_t          stride[3] = { 1, size[0], size[0] * size[1] };
  for (std::size_t step = 0; step < std::max({ levels[0], levels[1], levels[2] }); ++step)
  {
    bool lifted[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      lifted[axis] = step < levels[axis] && low[axis] % 2 == 0 && low[axis] >= 2;
      if (!lifted[axis])
      {
        continue;
      }
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      for (std::size_t i = 0; i < low[a1]; ++i)
        for (std::size_t j = 0; j < low[a2]; ++j)
        {
          LiftLine(a + i * stride[a1] + j * stride[a2], low[axis], stride[axis], scratch);
        }
    }
    std::array<std::size_t, 3> half;
    for (int axis = 0; axis < 3; ++axis)
    {
      half[axis] = lifted[axis] ? low[axis] / 2 : low[axis];
    }
    for (unsigned s = 1; s < 8; ++s)
    {
      Band band{ {}, {}, step * 8 + s };
      bool exists = true;
      for (int axis = 0; axis < 3; ++axis)
      {
        const bool high = (s >> axis) & 1;
        exists = exists && (!high || lifted[axis]);
        band.origin[axis] = high ? half[axis] : 0;
        band.extent[axis] = high ? low[axis] - half[axis] : half[axis];
      }
      if (exists)
      {
        bands.push_back(band);
      }
    }
    low = half;
  }
  bands.push_back({ { 0, 0, 0 }, low, 8 * 8 });
  return bands;
}

/** The generic model: a table per band and half octave of the causal neighbours' mean magnitude
 *  (left, above, behind twice, above-left and above-right once). */
constexpr std::size_t kGenericClasses = 24, kGenericKeys = 8 * 8 + 1;

void
AddGeneric(const std::int32_t * a, const std::array<std::size_t, 3> & size, const std::vector<Band> & bands,
           std::size_t slices, ContextStatistics & statistics)
{
  for (const Band & band : bands)
  {
    const auto & o = band.origin;
    const auto & e = band.extent;
    for (std::size_t z = 0; z < std::min(e[2], slices); ++z)
      for (std::size_t y = 0; y < e[1]; ++y)
        for (std::size_t x = 0; x < e[0]; ++x)
        {
          const auto at = [&](std::size_t xx, std::size_t yy, std::size_t zz) {
            return std::abs(a[((o[2] + zz) * size[1] + o[1] + yy) * size[0] + o[0] + xx]);
          };
          double sum = 0, weight = 0;
          const auto add = [&](bool inside, std::size_t xx, std::size_t yy, std::size_t zz, double w) {
            if (inside)
            {
              sum += w * at(xx, yy, zz);
              weight += w;
            }
          };
          add(x > 0, x - 1, y, z, 2);
          add(y > 0, x, y - 1, z, 2);
          add(z > 0, x, y, z - 1, 2);
          add(x > 0 && y > 0, x - 1, y - 1, z, 1);
          add(y > 0 && x + 1 < e[0], x + 1, y - 1, z, 1);
          const std::size_t context = band.key * kGenericClasses + HalfOctave(weight > 0 ? sum / weight : 0, kGenericClasses);
          statistics.Add(context, a[((o[2] + z) * size[1] + o[1] + y) * size[0] + o[0] + x]);
        }
  }
}

void
Report(const char * what, double bits, double voxels)
{
  std::printf("  %-52s %7.4f %7.3f\n", what, bits / voxels, 12 * voxels / bits);
}

void
Measure(const tfad::benchmarks::BenchmarkVolume & v)
{
  const auto &          size = v.geometry.size;
  const double          voxels = double(v.voxels.size());
  const tfad::BlockGrid grid(size);
  std::printf("%s (%zux%zux%zu): bits a voxel, ratio against 12 bits\n", v.name.c_str(), size[0], size[1], size[2]);
  std::printf(" the codec's transform (3D 5/3, 4 levels in 16^3 blocks); L1 counted at 16 bits a block\n");
  const std::vector<std::int32_t> all = CodecCoefficients(v, grid);
  const double                    firstLevel = 16.0 * grid.BlockCount();
  for (const BlockModel & model : BlockModels())
  {
    const auto [staticBits, adaptiveBits] = CodeLengths(model, all, grid.BlockCount());
    Report((std::string(model.name) + ", static").c_str(), staticBits + firstLevel, voxels);
    Report((std::string(model.name) + ", adapting in each block").c_str(), adaptiveBits + firstLevel, voxels);
  }
  std::printf(" one generic model on three transforms\n");
  ContextStatistics         codec(kGenericKeys * kGenericClasses), planar(kGenericKeys * kGenericClasses),
    slices(kGenericKeys * kGenericClasses);
  std::vector<std::int32_t> block(kBlockVoxels);
  const std::array<std::size_t, 3> cube{ kBlockSide, kBlockSide, kBlockSide };
  for (std::size_t b = 0; b < grid.BlockCount(); ++b)
  {
    grid.Extract(v.voxels.data(), b, block.data());
    std::vector<std::int32_t> copy = block;
    const auto bands = Transform(block.data(), cube, { 4, 4, 4 });
    if (!std::equal(block.begin(), block.end(), all.begin() + b * (kBlockVoxels + 1)))
    {
      throw std::logic_error("the research lifting differs from the codec's");
    }
    AddGeneric(block.data(), cube, bands, kBlockSide, codec);
    // x and y only; the slices the grid replicates past the volume's end are left out (a codec
    // without z levels would code them as copies of the slice before for nothing).
    AddGeneric(copy.data(), cube, Transform(copy.data(), cube, { 4, 4, 0 }), grid.ValidExtent(b)[2], planar);
  }
  for (std::size_t z = 0; z < size[2]; ++z)
  {
    const std::array<std::size_t, 3> slice{ size[0], size[1], 1 };
    std::vector<std::int32_t>        values(v.voxels.begin() + z * v.SliceVoxels(), v.voxels.begin() + (z + 1) * v.SliceVoxels());
    AddGeneric(values.data(), slice, Transform(values.data(), slice, { 6, 6, 0 }), 1, slices);
  }
  Report("3D, 4 levels, 16^3 blocks (the codec's)", codec.Bits() + firstLevel, voxels);
  Report("x and y only, 4 levels, 16^3 blocks", planar.Bits(), voxels);
  Report("whole slices, 2D, 6 levels (as OpenJPEG)", slices.Bits(), voxels);
}
} // namespace

int
main(int argc, char ** argv)
{
  try
  {
    const std::vector<std::string> names = tfad::benchmarks::VolumeNamesFromArguments(argc, argv);
    for (const std::string & name : names)
    {
      for (const auto & v : tfad::benchmarks::LoadBenchmarkVolumes({ name }, TFAD_SHARED_DATA_DIR))
      {
        Measure(v);
      }
    }
  }
  catch (const std::exception & e)
  {
    std::fprintf(stderr, "tfadCodingCeiling: %s\n", e.what());
    return 1;
  }
  return 0;
}
