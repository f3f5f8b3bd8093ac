#include "tfadLodSelector.h"
#include "tfadLodSelectorProbe.h"

#include "tfadLargeBufferAllocator.h"
#include "tfadMemoryLimit.h"
#include "tfadParallel.h"
#include "tfadProjectionVisibility.h"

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
  Fast,
  HighQuality,         ///< with each state's largest voxel ΔE, for virtually lossless
  ReconstructionError, ///< TF-blind: every block is ranked
  None                 ///< full and Uni: fixed levels
};

/** The block across face f of `block` (axis f / 2, towards + for odd f); none at the volume's edge. */
std::optional<std::size_t>
FaceNeighbour(const BlockGrid & grid, std::size_t block, std::size_t f)
{
  const auto &      counts = grid.BlockCounts();
  const auto        at = grid.BlockCoordinates(block);
  const std::size_t axis = f / 2, stride = axis == 0 ? 1 : axis == 1 ? counts[0] : counts[0] * counts[1];
  if (f % 2 ? at[axis] + 1 >= counts[axis] : at[axis] == 0)
  {
    return std::nullopt;
  }
  return f % 2 ? block + stride : block - stride;
}

SignificanceKind
SignificanceKindOf(LodScheme scheme)
{
  switch (scheme)
  {
    case LodScheme::HighQuality:
    case LodScheme::VirtuallyLossless:
      return SignificanceKind::HighQuality;
    case LodScheme::ReconstructionError:
      return SignificanceKind::ReconstructionError;
    case LodScheme::Full:
    case LodScheme::Uniform:
      return SignificanceKind::None;
    case LodScheme::Fast:
      break;
  }
  return SignificanceKind::Fast;
}
/** L16 for every block `read(b)` holds (the exhaustive significances decode them whole), else none. */
template <typename TRead>
std::vector<Level>
EveryReadBlockWhole(std::size_t blocks, const TRead & read)
{
  std::vector<Level> levels(blocks, Level::Discarded);
  for (std::size_t b = 0; b < blocks; ++b)
  {
    levels[b] = read(b) ? Level::L16 : Level::Discarded;
  }
  return levels;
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

bool
TakesTargetRatio(LodScheme scheme)
{
  return scheme == LodScheme::HighQuality || scheme == LodScheme::Fast || scheme == LodScheme::ReconstructionError;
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
                     double renderStep, Compositing compositing)
{
  SelectionRequest request;
  request.scheme = lod.scheme;
  request.ratio = lod.ratio;
  request.transferFunction = tf;
  request.occlusion = lod.occlusion;
  request.occlusionParameters = lod.occlusionParameters;
  request.precisionLayers = lod.precisionLayers;
  request.viewDirection = viewDirection;
  request.renderStep = renderStep;
  request.compositing = compositing;
  return request;
}

struct LodSelector::Cache
{
  // Significance stage
  std::string               significanceKey;
  std::vector<BlockClass>   classes;
  std::vector<Significance> significance;
  std::vector<Significance> peak; ///< HQ only: each state's largest voxel ΔE
  std::vector<bool>         apron;
  BlockHulls                hulls; ///< of the significance, for the queue; rebuilt with it
  bool                      hullsChoice = true;
  std::unique_ptr<TransferFunctionContent> content;
  std::vector<BlockOpacity> opacity; ///< Fast's, made when occlusion first needs it
  StepOpacityVolume         stepOpacity; ///< HQ's, per voxel, made when occlusion first needs it
  // Occlusion stage
  std::string        occlusionKey;
  std::vector<float> weights; ///< empty: occlusion off
  // Frame stage
  std::string        frameKey;
  std::vector<bool>  inFrame; ///< empty: no frame
  OcclusionWorkspace occlusionWorkspace;
  QueueWorkspace     queueWorkspace;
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
    for (std::size_t n = 0; n < kReadStateCount; ++n)
    {
      // At most kSegmentCount parts of under 64 KiB each (16-bit lengths in the index).
      m_Bytes[b][n] = static_cast<std::uint32_t>(reader.PrefixLength(b, kReadStates[n].level, kReadStates[n].precision));
    }
  }
}

LodSelector::~LodSelector() = default;

const std::vector<Significance> &
LodSelectorProbe::SignificanceOf(const LodSelector & selector)
{
  return selector.m_Cache->significance;
}

const std::vector<BlockClass> &
LodSelectorProbe::ClassesOf(const LodSelector & selector)
{
  return selector.m_Cache->classes;
}

const std::vector<float> &
LodSelectorProbe::WeightsOf(const LodSelector & selector)
{
  return selector.m_Cache->weights;
}

namespace
{
/** The `auto` rule: occlusion matters once some value of the volume has this opacity per mm. */
constexpr double kOpaqueAlphaPerMm = 0.25;

/** HQ's voxel opacities for occlusion before any block is decoded: room for the blocks the TF
 *  does not leave transparent (NoContent), which are read; the others pass all light. */
StepOpacityVolume
NoStepOpacity(const std::vector<BlockClass> & classes)
{
  std::vector<bool> mayBeOpaque(classes.size());
  for (std::size_t b = 0; b < classes.size(); ++b)
  {
    mayBeOpaque[b] = classes[b] != BlockClass::NoContent;
  }
  RequireMemory({ std::size_t(std::count(mayBeOpaque.begin(), mayBeOpaque.end(), true)), kBlockVoxels },
                "HQ's occlusion (one byte per voxel)");
  return StepOpacityVolume(mayBeOpaque);
}

bool
Applies(OcclusionMode mode, const TransferFunctionContent & content, Compositing compositing)
{
  return compositing == Compositing::Emission &&
         (mode == OcclusionMode::On || (mode == OcclusionMode::Auto && content.MaxAlpha() >= kOpaqueAlphaPerMm));
}
} // namespace

bool
LodSelector::OcclusionApplies(const SelectionRequest & request) const
{
  return Applies(request.occlusion,
                 TransferFunctionContent(request.transferFunction, m_Reader.Header().encoding, m_Low, m_High),
                 request.compositing);
}

bool
LodSelector::MayRead(std::size_t b) const
{
  return m_Cache->classes[b] != BlockClass::NoContent || m_Cache->apron[b];
}

template <typename TVisit>
void
LodSelector::DecodeEveryBlockWithContent(const TVisit & visit) const
{
  const std::size_t blocks = m_Metadata->size();
  const auto        withContent = [this](std::size_t b) { return m_Cache->classes[b] != BlockClass::NoContent; };
  m_Reader.Prefetch(EveryReadBlockWhole(blocks, withContent));
  ParallelFor(0, blocks, [&](std::size_t b) {
    if (withContent(b))
    {
      std::int16_t exact[kBlockVoxels];
      m_Reader.DecodeBlock(b, Level::L16, exact);
      visit(b, exact);
    }
  });
}

void
LodSelector::FastSignificanceOfReadBlocks()
{
  Cache &                            c = *m_Cache;
  const std::vector<BlockMetadata> & metadata = *m_Metadata;
  ParallelFor(0, metadata.size(), [&](std::size_t b) {
    if (!MayRead(b))
    {
      return;
    }
    NeighbourAverages neighbours;
    for (std::size_t f = 0; f < 6; ++f)
    {
      const auto n = FaceNeighbour(m_Reader.Grid(), b, f);
      if (n && MayRead(*n))
      {
        neighbours.averages[neighbours.count++] = metadata[*n].average;
      }
    }
    c.significance[b] = FastSignificance(metadata[b], *c.content, neighbours);
  });
}

namespace
{
struct PendingBlock // HQ: a block of the slab being decoded
{
  HighQualitySums sums;
  StateFaces      faces;
};
struct WaitingBlock // HQ: a block of the slab before, whose +z face waits for this slab
{
  HighQualitySums sums;
  FaceStates      top;
};

/** Decodes held blocks at every state and calls measure(k, states) for held block k, on the
 *  threads: in groups decoded side by side, SidecarReader::kBlocksDecodedTogether a group at
 *  most, and fewer where that would leave a thread idle. */
template <typename TMeasure>
void
DecodeHeldBlockStates(const SidecarReader & reader, const SidecarReader::HeldBlocks & held, const TMeasure & measure)
{
  const std::size_t blocks = held.Count();
  const std::size_t size =
    std::clamp<std::size_t>((blocks + ThreadCount() - 1) / ThreadCount(), 1, SidecarReader::kBlocksDecodedTogether);
  ParallelFor(0, (blocks + size - 1) / size, [&](std::size_t g) {
    thread_local std::vector<BlockStates> decoded(SidecarReader::kBlocksDecodedTogether);
    const std::size_t                     begin = g * size, end = std::min(blocks, begin + size);
    reader.DecodeBlockStates(held, begin, end - begin, decoded.data());
    for (std::size_t k = begin; k < end; ++k)
    {
      measure(k, decoded[k - begin]);
    }
  });
}

/** The blocks first + i, i < count, of a slab that `mayRead`, in order, into `read`;
 *  placeOf[i] = where in `read` block first + i is. */
template <typename TMayRead>
void
ReadPlaces(std::size_t first, std::size_t count, const TMayRead & mayRead, std::vector<std::size_t> & read,
           std::uint32_t * placeOf)
{
  read.clear();
  for (std::size_t i = 0; i < count; ++i)
  {
    if (mayRead(first + i))
    {
      placeOf[i] = std::uint32_t(read.size());
      read.push_back(first + i);
    }
  }
}
} // namespace

void
LodSelector::HighQualitySignificanceOfReadBlocks(const SelectionRequest & r)
{
  // Each block read is decoded once, at every state, its slab's blocks read at once. Its faces
  // towards neighbours need their exact faces, so the blocks go slab by slab along z: a slab's
  // blocks add their voxels and faces 0 to 4 (x and y neighbours in the slab, -z ones in the slab
  // before), and face 5 once the next slab is decoded: a slab's state faces, the +z ones of the
  // slab before and two slabs' exact faces are kept, not every block's states. The voxels'
  // opacities are taken on the way if this request asks for occlusion (a later one decodes them).
  Cache &                         c = *m_Cache;
  const TransferFunctionContent & content = *c.content;
  const BlockGrid &               grid = m_Reader.Grid();
  const std::size_t               blocks = m_Metadata->size();
  const bool occlusion = r.scheme == LodScheme::HighQuality && Applies(r.occlusion, content, r.compositing);
  c.stepOpacity = occlusion ? NoStepOpacity(c.classes) : StepOpacityVolume{};
  const StepOpacityTable stepOpacity(content, r.renderStep);
  m_Reader.Prefetch(EveryReadBlockWhole(blocks, [this](std::size_t b) { return MayRead(b); }));

  // Dense: the k-th block read of a slab takes place k, so that only as many entries are touched
  // as blocks are read (huge pages are cleared whole when first touched; in 4 KiB pages faulting
  // them in cost more). Not value-initialised: every entry is written before it is read.
  const std::size_t slab = grid.BlockCounts()[0] * grid.BlockCounts()[1];
  RequireMemory({ 2, slab, sizeof(BlockFaces) }, "HQ's exact block faces for two slabs");
  RequireMemory({ slab, sizeof(PendingBlock) + sizeof(WaitingBlock) }, "HQ's faces of every state for a slab of blocks");
  LargeArray<BlockFaces>     exact(2 * slab); // [parity * slab + k], the slab's parity along z
  LargeArray<PendingBlock>   current(slab);
  LargeArray<WaitingBlock>   waiting(slab);
  std::vector<std::uint32_t> placeOf(2 * slab); // [parity * slab + i] = k, for the i-th block of a slab read
  const auto                 exactOf = [&](std::size_t b) -> const BlockFaces & {
    const std::size_t parity = b / slab % 2 * slab;
    return exact[parity + placeOf[parity + b % slab]];
  };
  const auto addFace = [&](std::size_t b, const FaceStates & states, std::size_t f, HighQualitySums & into) {
    const auto n = FaceNeighbour(grid, b, f);
    if (n && MayRead(*n))
    {
      AddFaceDeltaE(states, exactOf(b)[f], f, exactOf(*n)[f ^ 1], grid.ValidExtent(b), content, into);
    }
  };
  // The loops go over the blocks read only: spread over the threads in chunks, the blocks not
  // read would leave some chunks empty and others full.
  std::vector<std::size_t> read, previousRead; // the slab's blocks read
  for (std::size_t first = 0; first <= blocks; first += slab)
  {
    const std::size_t parity = first / slab % 2 * slab; // past the last slab, only its face 5 is left:
    ReadPlaces(first, first < blocks ? slab : 0, [this](std::size_t b) { return MayRead(b); }, read, &placeOf[parity]);
    DecodeHeldBlockStates(m_Reader, m_Reader.ReadBlocksWhole(read), [&](std::size_t k, const BlockStates & states) {
      FacesOf(states[kFullState].data(), exact[parity + k]);
      if (std::uint8_t * opacity = occlusion ? c.stepOpacity.Block(read[k]) : nullptr)
      {
        stepOpacity.Apply(states[kFullState].data(), opacity);
      }
      current[k].sums = {};
      AddVoxelDeltaE(states, grid.ValidExtent(read[k]), content, current[k].sums);
      StateFacesOf(states, current[k].faces);
    });
    ParallelFor(0, previousRead.size() + read.size(), [&](std::size_t j) {
      if (j < previousRead.size())
      {
        const std::size_t b = previousRead[j];
        addFace(b, waiting[j].top, 5, waiting[j].sums);
        c.significance[b] = waiting[j].sums.sum;
        c.peak[b] = waiting[j].sums.peak;
        return;
      }
      const std::size_t k = j - previousRead.size();
      for (std::size_t f = 0; f < 5; ++f)
      {
        addFace(read[k], current[k].faces[f], f, current[k].sums);
      }
    });
    for (std::size_t k = 0; k < read.size(); ++k)
    {
      waiting[k] = { current[k].sums, current[k].faces[5] };
    }
    std::swap(previousRead, read);
  }
}

void
LodSelector::ReconstructionErrorOfReadBlocks()
{
  const std::size_t        blocks = m_Metadata->size();
  const std::size_t        slab = m_Reader.Grid().BlockCounts()[0] * m_Reader.Grid().BlockCounts()[1];
  std::vector<std::size_t> read; // a slab's blocks read, held at once
  m_Reader.Prefetch(EveryReadBlockWhole(blocks, [this](std::size_t b) { return MayRead(b); }));
  for (std::size_t first = 0; first < blocks; first += slab)
  {
    read.clear();
    for (std::size_t b = first; b < std::min(blocks, first + slab); ++b)
    {
      if (MayRead(b))
      {
        read.push_back(b);
      }
    }
    DecodeHeldBlockStates(m_Reader, m_Reader.ReadBlocksWhole(read), [&](std::size_t k, const BlockStates & states) {
      m_Cache->significance[read[k]] = ReconstructionErrorSignificance(states, m_Reader.Grid().ValidExtent(read[k]));
    });
  }
}

double
LodSelector::UpdateSignificance(const SelectionRequest & r)
{
  Cache &                            c = *m_Cache;
  const std::vector<BlockMetadata> & metadata = *m_Metadata;
  const std::size_t                  blocks = metadata.size();
  std::ostringstream                 key;
  key.precision(17);
  const SignificanceKind kind = SignificanceKindOf(r.scheme);
  key << int(kind) << '|' << r.renderStep << '|' << r.transferFunction.ToJson();
  if (key.str() == c.significanceKey)
  {
    return 0;
  }
  const auto start = Clock::now();
  c.content = std::make_unique<TransferFunctionContent>(r.transferFunction, m_Reader.Header().encoding, m_Low, m_High);
  c.classes.assign(blocks, BlockClass::Varying);
  c.significance.assign(blocks, Significance{});
  c.peak.assign(kind == SignificanceKind::HighQuality ? blocks : 0, Significance{});
  if (kind != SignificanceKind::ReconstructionError)
  {
    ParallelFor(0, blocks, [&](std::size_t b) { c.classes[b] = c.content->Classify(metadata[b].minimum, metadata[b].maximum); });
  }
  c.apron = InterpolationApron(m_Reader.Grid(), c.classes);
  c.hulls = {};
  c.stepOpacity = {};
  if (kind == SignificanceKind::Fast)
  {
    FastSignificanceOfReadBlocks();
  }
  else if (kind == SignificanceKind::HighQuality)
  {
    HighQualitySignificanceOfReadBlocks(r);
  }
  else if (kind == SignificanceKind::ReconstructionError)
  {
    ReconstructionErrorOfReadBlocks();
  }
  c.opacity.clear();
  c.significanceKey = key.str();
  c.occlusionKey.clear();
  ++m_Counters.significance;
  return Milliseconds(start);
}

double
LodSelector::UpdateViewWeights(const SelectionRequest & r, bool needsOcclusion, bool needsProjectionWeights)
{
  Cache &            c = *m_Cache;
  std::ostringstream key;
  key.precision(17);
  key << needsOcclusion << needsProjectionWeights << CompositingName(r.compositing);
  if (needsOcclusion || needsProjectionWeights) // else the direction changes nothing
  {
    key << '|' << r.viewDirection[0] << ',' << r.viewDirection[1] << ',' << r.viewDirection[2] << '|'
        << r.occlusionParameters.cAlpha << ',' << r.occlusionParameters.cN << ',' << r.occlusionParameters.lightExponent;
  }
  if (key.str() == c.occlusionKey)
  {
    return 0;
  }
  const auto              start = Clock::now();
  const ImageGeometry &   geometry = m_Reader.Header().geometry;
  const glm::dvec3        direction = glm::normalize(r.viewDirection);
  c.weights.clear();
  if (needsOcclusion && SignificanceKindOf(r.scheme) == SignificanceKind::HighQuality)
  {
    // HQ has read every block it may select: its occlusion is the light of their decoded voxels.
    if (c.stepOpacity.Empty())
    {
      c.stepOpacity = NoStepOpacity(c.classes);
      const StepOpacityTable stepOpacity(*c.content, r.renderStep);
      DecodeEveryBlockWithContent(
        [&](std::size_t b, const std::int16_t * exact) { stepOpacity.Apply(exact, c.stepOpacity.Block(b)); });
    }
    c.weights = DecodedOcclusionWeights(m_Reader.Grid(), geometry, c.stepOpacity, direction,
                                        r.occlusionParameters.lightExponent, r.renderStep, &c.occlusionWorkspace);
  }
  else if (needsOcclusion)
  {
    if (c.opacity.empty())
    {
      c.opacity = EstimateBlockOpacity(*m_Metadata, *c.content, r.renderStep);
    }
    c.weights = OcclusionWeights(m_Reader.Grid(), geometry, c.opacity, direction, r.occlusionParameters, r.renderStep,
                                 &c.occlusionWorkspace);
  }
  else if (needsProjectionWeights)
  {
    c.weights = ProjectionWeights(m_Reader.Grid(), geometry, *m_Metadata, direction, r.compositing);
  }
  c.occlusionKey = key.str();
  c.queueKey.clear();
  if (!needsOcclusion && !needsProjectionWeights)
  {
    return 0;
  }
  ++m_Counters.occlusion;
  return Milliseconds(start);
}

void
LodSelector::UpdateFrame(const SelectionRequest & r)
{
  Cache &            c = *m_Cache;
  std::ostringstream key;
  key.precision(17);
  const bool framed = r.frame && r.scheme != LodScheme::Full; // the reference reads every block
  if (framed)
  {
    const Camera & camera = r.frame->camera;
    key << int(camera.projection) << ',' << camera.fieldHeight << ',' << camera.viewAngle;
    for (const glm::dvec3 & v : { camera.eye, camera.target, camera.up })
    {
      key << ',' << v[0] << ',' << v[1] << ',' << v[2];
    }
    key << ',' << r.frame->width << 'x' << r.frame->height;
  }
  if (key.str() != c.frameKey)
  {
    c.inFrame = framed ? BlocksInFrame(m_Reader.Grid(), m_Reader.Header().geometry, *r.frame) : std::vector<bool>{};
    m_Counters.frame += framed;
    c.frameKey = key.str();
    c.queueKey.clear();
  }
}

SelectionOutcome
LodSelector::Queue(const SelectionRequest & r)
{
  Cache &           c = *m_Cache;
  const std::size_t blocks = m_Metadata->size();
  const double      budget = TwelveBitBytes(m_Reader.Header().geometry.VoxelCount()) / r.ratio - double(m_Reader.MetadataBytes());
  const auto        dataBudget = static_cast<std::uint64_t>(std::max(0.0, budget));
  const StateChoice choice{ r.precisionLayers };
  // Outside the frame a block is read as if it had no content: no pixel shows it.
  std::vector<BlockClass> classes = c.classes;
  std::vector<bool>       apron = r.interpolationApron ? c.apron : std::vector<bool>{};
  for (std::size_t b = 0; b < blocks && !c.inFrame.empty(); ++b)
  {
    if (!c.inFrame[b])
    {
      classes[b] = BlockClass::NoContent;
      if (!apron.empty())
      {
        apron[b] = false;
      }
    }
  }
  SelectionOutcome outcome;
  switch (r.scheme)
  {
    case LodScheme::Full:
      outcome.selection = Uniform(blocks, Level::L16, m_Bytes);
      break;
    case LodScheme::Uniform:
      outcome.selection = Uniform(blocks, Level::L8, m_Bytes, c.inFrame);
      break;
    case LodScheme::VirtuallyLossless:
      outcome.selection = VirtuallyLossless(classes, c.peak, m_Bytes, kVirtuallyLosslessDeltaE, choice, apron);
      break;
    case LodScheme::Fast:
    case LodScheme::HighQuality:
    case LodScheme::ReconstructionError:
      if (c.hulls.first.empty() || c.hullsChoice != choice.precisionLayers)
      {
        c.hulls = Hulls(c.significance, m_Bytes, choice);
        c.hullsChoice = choice.precisionLayers;
      }
      outcome.selection = Prioritize(classes, c.hulls, c.weights, m_Bytes, dataBudget, apron, &c.queueWorkspace);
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
          static_cast<std::int16_t>(c.content->StandIn((*m_Metadata)[b].minimum, (*m_Metadata)[b].maximum));
      }
    }
  }
  return outcome;
}

double
LodSelector::UpdateQueue(const SelectionRequest & r, bool needsOcclusion)
{
  Cache &            c = *m_Cache;
  std::ostringstream key;
  key.precision(17);
  key << LodSchemeName(r.scheme) << '|' << r.ratio << '|' << r.precisionLayers << r.interpolationApron;
  if (key.str() == c.queueKey)
  {
    return 0;
  }
  const auto       start = Clock::now();
  SelectionOutcome outcome = Queue(r);
  outcome.bytes = m_Reader.MetadataBytes() + outcome.selection.dataBytes;
  outcome.achievedRatio = RatioAgainstTwelveBits(m_Reader.Header().geometry.VoxelCount(), outcome.bytes);
  outcome.occlusionUsed = needsOcclusion;
  const bool targeted =
    r.scheme == LodScheme::Fast || r.scheme == LodScheme::HighQuality || r.scheme == LodScheme::ReconstructionError;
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
  return Milliseconds(start);
}

SelectionOutcome
LodSelector::Select(const SelectionRequest & r)
{
  const double significanceMs = UpdateSignificance(r);
  // The view's weights: occlusion for emission; for a projection, which blocks' extremes another
  // block's range hides (the significance stays emission's: the extreme alone measured worse,
  // docs/Lod.md).
  const bool   weighted = r.scheme == LodScheme::Fast || r.scheme == LodScheme::HighQuality;
  const bool   needsOcclusion = weighted && Applies(r.occlusion, *m_Cache->content, r.compositing);
  const bool   needsProjectionWeights = weighted && r.compositing != Compositing::Emission;
  const double occlusionMs = UpdateViewWeights(r, needsOcclusion, needsProjectionWeights);
  UpdateFrame(r);
  const double     queueMs = UpdateQueue(r, needsOcclusion);
  SelectionOutcome result = m_Cache->outcome;
  result.significanceMs = significanceMs;
  result.occlusionMs = occlusionMs;
  result.queueMs = queueMs;
  return result;
}

} // namespace tfad
