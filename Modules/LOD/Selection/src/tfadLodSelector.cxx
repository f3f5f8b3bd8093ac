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

/** The significance a scheme needs (what the significance cache depends on besides the TF). */
enum class SignificanceKind
{
  Fast,                ///< also tells the significant blocks for virtually lossless
  HighQuality,
  ReconstructionError, ///< TF-blind: every block is ranked
  None                 ///< full and Uni: fixed levels
};

SignificanceKind
SignificanceKindOf(LodScheme scheme)
{
  switch (scheme)
  {
    case LodScheme::HighQuality:
      return SignificanceKind::HighQuality;
    case LodScheme::ReconstructionError:
      return SignificanceKind::ReconstructionError;
    case LodScheme::Full:
    case LodScheme::Uniform:
      return SignificanceKind::None;
    case LodScheme::Fast:
    case LodScheme::VirtuallyLossless:
      break;
  }
  return SignificanceKind::Fast;
}
} // namespace

namespace
{
/** The names of every value of an enumeration, in the order of `values`. */
template <typename TEnum, std::size_t N, typename TName>
std::vector<std::string>
NamesOf(const std::array<TEnum, N> & values, TName name)
{
  std::vector<std::string> names;
  for (const TEnum value : values)
  {
    names.push_back(name(value));
  }
  return names;
}

/** The value named `name`; throws std::invalid_argument listing the names. */
template <typename TEnum, std::size_t N, typename TName>
TEnum
ParseName(const std::string & name, const std::array<TEnum, N> & values, TName nameOf, const char * what)
{
  std::string choices;
  for (const TEnum value : values)
  {
    if (nameOf(value) == name)
    {
      return value;
    }
    choices += (choices.empty() ? "" : ", ") + nameOf(value);
  }
  throw std::invalid_argument(std::string("unknown ") + what + " '" + name + "' (" + choices + ")");
}
} // namespace

std::vector<std::string>
LodSchemeNames()
{
  return NamesOf(kLodSchemes, LodSchemeName);
}

LodScheme
ParseLodScheme(const std::string & name)
{
  return ParseName(name, kLodSchemes, LodSchemeName, "scheme");
}

std::string
OcclusionModeName(OcclusionMode mode)
{
  switch (mode)
  {
    case OcclusionMode::Auto:
      return "auto";
    case OcclusionMode::On:
      return "on";
    case OcclusionMode::Off:
      return "off";
  }
  return "?";
}

std::vector<std::string>
OcclusionModeNames()
{
  return NamesOf(kOcclusionModes, OcclusionModeName);
}

OcclusionMode
ParseOcclusionMode(const std::string & name)
{
  return ParseName(name, kOcclusionModes, OcclusionModeName, "occlusion mode");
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

SelectionRequest
MakeSelectionRequest(const LodSettings & lod, const TransferFunction & tf, const glm::dvec3 & viewDirection,
                     double renderStep)
{
  SelectionRequest request;
  request.scheme = lod.scheme;
  request.ratio = lod.ratio;
  request.transferFunction = tf;
  request.occlusion = lod.occlusion;
  request.occlusionParameters = lod.occlusionParameters;
  request.viewDirection = viewDirection;
  request.renderStep = renderStep;
  return request;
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
  : LodSelector(reader, {})
{}

LodSelector::LodSelector(const SidecarReader & reader, std::vector<BlockMetadata> metadata)
  : m_Reader(reader)
  , m_OwnMetadata(std::move(metadata))
  , m_Metadata(m_OwnMetadata.empty() ? &reader.Metadata() : &m_OwnMetadata)
  , m_Cache(std::make_unique<Cache>())
{
  const std::size_t blocks = reader.Grid().BlockCount();
  if (m_Metadata->size() != blocks)
  {
    throw std::invalid_argument("the meta-data must have one record per block of the file");
  }
  m_Low = 32767;
  m_High = -32768;
  for (const BlockMetadata & m : *m_Metadata)
  {
    m_Low = std::min<int>(m_Low, m.minimum);
    m_High = std::max<int>(m_High, m.maximum);
  }
  m_Bytes.resize(blocks);
  for (std::size_t b = 0; b < blocks; ++b)
  {
    for (const Level level : kReadLevels)
    {
      m_Bytes[b][PartIndex(level)] = reader.PrefixLength(b, level);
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
  const std::vector<BlockMetadata> & metadata = *m_Metadata;
  const std::size_t                  blocks = metadata.size();
  const sidecar::Header &            header = m_Reader.Header();
  double                             significanceMs = 0, occlusionMs = 0, queueMs = 0;

  // Stage 1: classification and significance (depend on the TF and the kind of significance).
  std::ostringstream key;
  key.precision(17);
  const SignificanceKind kind = SignificanceKindOf(r.scheme);
  key << int(kind) << '|' << r.renderStep << '|' << r.transferFunction.ToJson();
  if (key.str() != c.significanceKey)
  {
    const auto start = Clock::now();
    c.content = std::make_unique<TransferFunctionContent>(r.transferFunction, header.encoding, m_Low, m_High);
    const TransferFunctionContent & content = *c.content;
    c.classes.assign(blocks, BlockClass::Varying);
    c.significance.assign(blocks, Significance{});
    ParallelFor(0, blocks, [&](std::size_t b) {
      if (kind != SignificanceKind::ReconstructionError)
      {
        c.classes[b] = content.Classify(metadata[b].minimum, metadata[b].maximum);
      }
      if (c.classes[b] != BlockClass::Varying || kind == SignificanceKind::None)
      {
        return;
      }
      if (kind == SignificanceKind::Fast)
      {
        c.significance[b] = FastSignificance(metadata[b], content);
        return;
      }
      BlockLevels levels;
      m_Reader.DecodeBlockLevels(b, levels);
      const auto valid = m_Reader.Grid().ValidExtent(b);
      c.significance[b] =
        kind == SignificanceKind::HighQuality ? HighQualitySignificance(levels, valid, content)
                                              : ReconstructionErrorSignificance(levels, valid);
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
      c.weights = OcclusionWeights(m_Reader.Grid(), header.geometry, c.opacity, glm::normalize(r.viewDirection),
                                   r.occlusionParameters, r.renderStep);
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
    const std::uint64_t voxels = header.geometry.VoxelCount();
    const double        budget = TwelveBitBytes(voxels) / r.ratio - double(m_Reader.MetadataBytes());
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
        outcome.selection = Uniform(blocks, Level::L16, m_Bytes);
        break;
      case LodScheme::Uniform:
        outcome.selection = Uniform(blocks, Level::L8, m_Bytes);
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
    if (outcome.selection.distribution[Level::Discarded] > 0)
    {
      outcome.selection.standIns.assign(blocks, 0);
      for (std::size_t b = 0; b < blocks; ++b)
      {
        if (outcome.selection.levels[b] == Level::Discarded)
        {
          outcome.selection.standIns[b] =
            static_cast<std::int16_t>(c.content->StandIn(metadata[b].minimum, metadata[b].maximum));
        }
      }
    }
    outcome.bytes = m_Reader.MetadataBytes() + outcome.selection.dataBytes;
    outcome.achievedRatio = RatioAgainstTwelveBits(voxels, outcome.bytes);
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
