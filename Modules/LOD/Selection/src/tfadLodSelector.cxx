#include "tfadLodSelector.h"

#include "tfadParallel.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tfad
{
namespace
{
using Clock = std::chrono::steady_clock;
double
Milliseconds(Clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/** The kind of significance a scheme needs (what the significance cache depends on besides the TF). */
int
SignificanceKind(LodScheme scheme)
{
  switch (scheme)
  {
    case LodScheme::HighQuality:
      return 1;
    case LodScheme::ReconstructionError:
      return 2;
    case LodScheme::Full:
    case LodScheme::Uniform:
      return 3; // none needed
    default:
      return 0; // Fast significance, also used to tell significant blocks for virtually lossless
  }
}
} // namespace

LodScheme
ParseLodScheme(const std::string & name)
{
  for (LodScheme s : { LodScheme::Full, LodScheme::VirtuallyLossless, LodScheme::HighQuality, LodScheme::Fast,
                       LodScheme::ReconstructionError, LodScheme::Uniform })
  {
    if (LodSchemeName(s) == name)
    {
      return s;
    }
  }
  throw std::invalid_argument("unknown scheme '" + name + "' (full, virtually-lossless, hq, fast, rece, uni)");
}

OcclusionMode
ParseOcclusionMode(const std::string & name)
{
  if (name == "auto" || name == "on" || name == "off")
  {
    return name == "on" ? OcclusionMode::On : name == "off" ? OcclusionMode::Off : OcclusionMode::Auto;
  }
  throw std::invalid_argument("unknown occlusion mode '" + name + "' (auto, on, off)");
}

std::string
LodSchemeName(LodScheme scheme)
{
  switch (scheme)
  {
    case LodScheme::Full:
      return "full";
    case LodScheme::VirtuallyLossless:
      return "virtually-lossless";
    case LodScheme::HighQuality:
      return "hq";
    case LodScheme::Fast:
      return "fast";
    case LodScheme::ReconstructionError:
      return "rece";
    case LodScheme::Uniform:
      return "uni";
  }
  return "?";
}

struct LodSelector::Cache
{
  // Significance stage
  std::string               significanceKey;
  std::vector<BlockClass>   classes;
  std::vector<Significance> significance;
  std::unique_ptr<TransferFunctionContent> content;
  std::vector<BlockOpacity> opacity; ///< made when occlusion first needs it
  // Occlusion stage
  std::string        occlusionKey;
  std::vector<float> weights; ///< empty: occlusion off
  // Queue stage
  std::string      queueKey;
  SelectionOutcome outcome;
};

LodSelector::LodSelector(const SidecarReader & reader)
  : m_Reader(reader)
  , m_Cache(std::make_unique<Cache>())
{
  const std::size_t blocks = reader.Grid().BlockCount();
  m_Low = 32767;
  m_High = -32768;
  for (const BlockMetadata & m : reader.Metadata())
  {
    m_Low = std::min<int>(m_Low, m.minimum);
    m_High = std::max<int>(m_High, m.maximum);
  }
  m_Bytes.resize(blocks);
  for (std::size_t b = 0; b < blocks; ++b)
  {
    for (std::size_t part = 0; part < 5; ++part)
    {
      m_Bytes[b][part] = reader.PrefixLength(b, wavelet::kPartLevel[part]);
    }
  }
}

LodSelector::~LodSelector() = default;

namespace
{
/** The `auto` rule: occlusion matters once some value of the volume has this opacity per mm. */
constexpr double kOpaqueAlphaPerMm = 0.25;

bool
Applies(OcclusionMode mode, const TransferFunctionContent & content)
{
  return mode == OcclusionMode::On || (mode == OcclusionMode::Auto && content.MaxAlpha() >= kOpaqueAlphaPerMm);
}
} // namespace

bool
LodSelector::OcclusionApplies(const SelectionRequest & request) const
{
  return Applies(request.occlusion,
                 TransferFunctionContent(request.transferFunction, m_Reader.Header().encoding, m_Low, m_High));
}

SelectionOutcome
LodSelector::Select(const SelectionRequest & r)
{
  Cache &                            c = *m_Cache;
  const std::vector<BlockMetadata> & metadata = m_Reader.Metadata();
  const std::size_t                  blocks = metadata.size();
  const sidecar::Header &            header = m_Reader.Header();
  double                             significanceMs = 0, occlusionMs = 0, queueMs = 0;

  // Stage 1: classification and significance (depend on the TF and the kind of significance).
  std::ostringstream key;
  key.precision(17);
  key << SignificanceKind(r.scheme) << '|' << r.renderStep << '|' << r.transferFunction.ToJson();
  if (key.str() != c.significanceKey)
  {
    const auto start = Clock::now();
    c.content = std::make_unique<TransferFunctionContent>(r.transferFunction, header.encoding, m_Low, m_High);
    const TransferFunctionContent & content = *c.content;
    c.classes.assign(blocks, BlockClass::Varying);
    c.significance.assign(blocks, Significance{});
    const int kind = SignificanceKind(r.scheme);
    ParallelFor(0, blocks, r.threads, [&](std::size_t b) {
      if (kind != 2)
      {
        c.classes[b] = content.Classify(metadata[b].minimum, metadata[b].maximum);
      }
      if (c.classes[b] != BlockClass::Varying || kind == 3)
      {
        return;
      }
      if (kind == 0)
      {
        c.significance[b] = FastSignificance(metadata[b], content);
        return;
      }
      BlockLevels levels;
      m_Reader.DecodeBlockLevels(b, levels);
      const auto valid = m_Reader.Grid().ValidExtent(b);
      c.significance[b] =
        kind == 1 ? HighQualitySignificance(levels, valid, content) : ReconstructionErrorSignificance(levels, valid);
    });
    c.opacity.clear();

    c.significanceKey = key.str();
    c.occlusionKey.clear();
    ++m_Counters.significance;
    significanceMs = Milliseconds(start);
  }

  // Stage 2: occlusion (depends on the TF and the viewpoint).
  const bool useOcclusion = Applies(r.occlusion, *c.content);
  // Occlusion weighs the priority queues; virtually lossless keeps every significant block whole.
  const bool needsOcclusion = useOcclusion && (r.scheme == LodScheme::Fast || r.scheme == LodScheme::HighQuality);
  key.str("");
  key << needsOcclusion;
  if (needsOcclusion) // without occlusion the viewpoint changes nothing
  {
    key << '|' << r.viewDirection[0] << ',' << r.viewDirection[1] << ',' << r.viewDirection[2] << '|'
        << r.occlusionParameters.cAlpha << ',' << r.occlusionParameters.cN;
  }
  if (key.str() != c.occlusionKey)
  {
    const auto start = Clock::now();
    c.weights.clear();
    if (needsOcclusion)
    {
      if (c.opacity.empty())
      {
        c.opacity = EstimateBlockOpacity(metadata, *c.content, r.renderStep);
      }
      c.weights = OcclusionWeights(m_Reader.Grid(), header.geometry, c.opacity, Normalized(r.viewDirection),
                                   r.occlusionParameters, r.renderStep, r.threads);
      ++m_Counters.occlusion;
      occlusionMs = Milliseconds(start);
    }
    c.occlusionKey = key.str();
    c.queueKey.clear();
  }

  // Stage 3: the queue (depends on all of the above and the ratio).
  key.str("");
  key << LodSchemeName(r.scheme) << '|' << r.ratio;
  if (key.str() != c.queueKey)
  {
    const auto start = Clock::now();
    const double twelveBit = double(header.geometry.VoxelCount()) * 1.5;
    const double budget = twelveBit / r.ratio - double(m_Reader.MetadataBytes());
    const auto   dataBudget = static_cast<std::uint64_t>(std::max(0.0, budget));
    std::vector<Significance> weighted = c.significance;
    for (std::size_t b = 0; b < blocks && !c.weights.empty(); ++b)
    {
      for (double & s : weighted[b])
      {
        s *= c.weights[b];
      }
    }
    SelectionOutcome outcome;
    switch (r.scheme)
    {
      case LodScheme::Full:
        outcome.selection = Uniform(blocks, 16, m_Bytes);
        break;
      case LodScheme::Uniform:
        outcome.selection = Uniform(blocks, 8, m_Bytes);
        break;
      case LodScheme::VirtuallyLossless:
        outcome.selection = VirtuallyLossless(c.classes, weighted, m_Bytes);
        break;
      case LodScheme::Fast:
        outcome.selection = PrioritizeFast(c.classes, weighted, m_Bytes, dataBudget);
        break;
      case LodScheme::HighQuality:
      case LodScheme::ReconstructionError:
        outcome.selection = PrioritizeHighQuality(c.classes, weighted, m_Bytes, dataBudget);
        break;
    }
    if (outcome.selection.distribution[5] > 0)
    {
      outcome.selection.standIns.assign(blocks, 0);
      for (std::size_t b = 0; b < blocks; ++b)
      {
        if (outcome.selection.levels[b] == 0)
        {
          outcome.selection.standIns[b] =
            static_cast<std::int16_t>(c.content->StandIn(metadata[b].minimum, metadata[b].maximum));
        }
      }
    }
    outcome.bytes = m_Reader.MetadataBytes() + outcome.selection.dataBytes;
    outcome.achievedRatio = twelveBit / double(outcome.bytes);
    outcome.occlusionUsed = !c.weights.empty();
    const bool targeted = r.scheme == LodScheme::Fast || r.scheme == LodScheme::HighQuality ||
                          r.scheme == LodScheme::ReconstructionError;
    if (targeted && !outcome.selection.budgetMet)
    {
      outcome.note = "target ratio not reachable: even the minimum selection reads more";
    }
    else if (targeted && outcome.achievedRatio > r.ratio * 1.05)
    {
      outcome.note = "target ratio not reached from below: everything significant is at L16 already";
    }
    c.outcome = outcome;
    c.queueKey = key.str();
    ++m_Counters.queue;
    queueMs = Milliseconds(start);
  }
  SelectionOutcome result = c.outcome;
  result.significanceMs = significanceMs;
  result.occlusionMs = occlusionMs;
  result.queueMs = queueMs;
  return result;
}

} // namespace tfad
