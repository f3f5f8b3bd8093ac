// The pre-integrated march of kLanes rays at once, in the lane set of the file that includes
// this one (tfadRayCasterPacketsAvx2.cxx, tfadRayCasterPacketsAvx512.cxx).
#include "tfadPacketSamplers.hxx"

#include <cmath>
#include <limits>

namespace tfad::TFAD_PACKET_LANES
{
/** \class PacketMarch
 * \brief The pre-integrated march of up to kLanes rays at once (RayCaster::RenderWith).
 *
 * The constructor sets the lanes up (each ray rebased at its entry, the tables, the shading
 * frame); Run steps them along the lattice: sample, classify the segment, shade it, composite
 * it, then jump over empty space where every running lane lies in it. With adaptive sampling
 * each lane keeps its own lattice (its block's stride, the first point past its face) and skips
 * empty space on its own, as one ray does; the packet steps to the next point any lane needs.
 */
template <typename TLanes, bool kAdaptive>
class PacketMarch
{
public:
  TFAD_PACKET_TARGET PacketMarch(const RayCaster & caster, const TLanes & volume, const Ray * rays, std::size_t count)
    : m_Caster(caster)
    , m_Settings(caster.m_Settings)
    , m_Volume(volume)
    , m_Count(count)
    , m_Step(caster.m_Settings.step)
    , m_Tables{ caster.m_PreIntegrated.Tables(), Set(caster.m_PreIntegrated.Low()), Set(caster.m_PreIntegrated.Last()),
                SetInts(caster.m_PreIntegrated.LastCell()) }
  {
    EnterLanes(rays);
    if (m_Settings.shading)
    {
      SetUpShading(rays);
    }
  }

  /** Marches every lane to its exit or to opacity and writes the pixels (premultiplied RGBA). */
  TFAD_PACKET_TARGET void Run(float * const * pixels);
  /** MIP or MinIP (RayCaster::MarchExtremum in the lanes): the extreme sample of each lane on its
   *  lattice, crossing the cells that cannot change any running lane's pixel together. */
  TFAD_PACKET_TARGET void RunExtremum(float * const * pixels);

private:
  /** A sample of the volume: its value, where it lies and the empty-space cell it lies in. */
  struct Fetched
  {
    Floats              value, position[3];
    alignas(kAlign) int cell[kLanes];
  };
  /** A segment's opacity and premultiplied colour per lane. */
  struct Segment
  {
    Floats alpha, colour[3];
  };
  /** The lanes' state between two lattice points. */
  struct Lanes
  {
    PreparedLanes previous;
    Floats        tPrevious, red, green, blue, alpha;
    Mask          finished;
    long long     k;
  };
  /** Adaptive sampling: each lane's next lattice point, as the one-ray march's NextLatticePoint
   *  from the block its last sample lies in (all 1 with fixed sampling). Lattice points as
   *  floats: exact below 2^24, as m_FirstLattice. */
  struct Lattices
  {
    alignas(kAlign) float next[kLanes];
    alignas(kAlign) float stride[kLanes];   ///< the block's spacing: lattice points per sample
    alignas(kAlign) float pastFace[kLanes]; ///< the first lattice point past the block's face (+inf: none before the exit)
    alignas(kAlign) float landing[kLanes];  ///< where the lane last landed after empty space (no jump from there)
  };

  TFAD_PACKET_TARGET void   EnterLanes(const Ray * rays);
  TFAD_PACKET_TARGET void   SetUpShading(const Ray * rays);
  TFAD_PACKET_TARGET Floats Lattice(long long n) const { return Min(Set(float(double(n) * m_Step)), m_Exit); }
  TFAD_PACKET_TARGET void   Fetch(Floats t, Fetched & into) const
  {
    const Floats relative = Sub(t, m_Enter);
    into.position[0] = MulAdd(relative, m_B[0], m_A[0]);
    into.position[1] = MulAdd(relative, m_B[1], m_A[1]);
    into.position[2] = MulAdd(relative, m_B[2], m_A[2]);
    into.value = m_Volume.Sample(into.position[0], into.position[1], into.position[2], into.cell);
  }
  /** Composites the segment up to the sample `value` at `t` in the lanes of `active`, which
   *  then keep that sample as the start of their next segment. */
  TFAD_PACKET_TARGET void Composite(const Fetched & sample, const PreparedLanes & value, Floats t, Mask active,
                                    Lanes & lanes);
  TFAD_PACKET_TARGET Segment Classify(const PreparedLanes & front, const PreparedLanes & back, Floats length,
                                      Mask active) const;
  TFAD_PACKET_TARGET void    Shade(const Fetched & sample, Mask active, Segment & segment);
  /** When every running lane's sample lies in an empty cell, jumps all of them to the last
   *  lattice point that is still inside every one of those cells or their empty macro-cells (and
   *  before any waiting lane's start): the segments skipped have no opacity. Refetches the
   *  sample in flight; returns the samples taken. */
  TFAD_PACKET_TARGET unsigned SkipEmptySpace(const Fetched & sample, Mask started, Lanes & lanes, Fetched & inFlight);
  /** The last lattice point every running lane may jump to through empty space; below `k` when
   *  one of them is not in empty space. */
  TFAD_PACKET_TARGET long long EmptyUntil(const Fetched & sample, unsigned running, Mask finished, long long k) const;
  /** Adaptive sampling: the lanes of `moved` sampled at lattice point `k` (in the cells
   *  `cell`) go on at their blocks' next lattice points; a lane past its block's face looks its
   *  new block up. Each skips empty space on its own, as one ray does: from a sample in an
   *  empty cell to the last lattice point inside its empty space (the segment has no opacity). */
  TFAD_PACKET_TARGET void Advance(Mask moved, long long k, const int * cell);
  /** The block a lane's point at `t` lies in: its spacing and first lattice point past its face. */
  void EnterBlock(int lane, double t);
  /** Counts the lanes of `sampled` by their blocks' spacing (adaptive sampling). */
  TFAD_PACKET_TARGET void CountBySpacing(Mask sampled)
  {
    const Floats stride = Load(m_Lattices.stride);
    for (std::size_t n = 0; n < m_BySpacing.size(); ++n)
    {
      m_BySpacing[n] += Count(And(sampled, Eq(stride, Set(float(1u << n)))));
    }
  }
  /** The next lattice point any lane not `finished` samples (adaptive sampling; else k + 1). */
  TFAD_PACKET_TARGET long long NextK(long long k, Mask finished) const;
  /** `extreme` and every 32nd lattice point of each lane not `finished` (CoarseExtreme). */
  TFAD_PACKET_TARGET Floats CoarseExtremes(Floats extreme, Mask finished, bool maximum, std::uint64_t & samples) const;
  /** The lanes whose samples in the cells `cell` cannot change their pixels, given their
   *  extremes so far (MarchExtremum's `beaten`). */
  TFAD_PACKET_TARGET Mask Beaten(const int * cell, Floats extreme, bool maximum) const;
  /** The last lattice point every lane of `running` may jump to through its beaten cell, or its
   *  macro-cell if that is beaten as a whole (and before any waiting lane's start); marks the
   *  lanes that end there finished. Below `k` when there is none. */
  TFAD_PACKET_TARGET long long BeatenUntil(const Fetched & sample, unsigned running, Floats extreme, bool maximum,
                                           long long k, unsigned & ending) const;

  const RayCaster &            m_Caster;
  const RenderSettings &       m_Settings;
  const TLanes &               m_Volume;
  std::size_t                  m_Count;
  double                       m_Step;
  TablesView                   m_Tables;
  // Per lane: the ray rebased at its entry, p = a + (t - tEnter) b; lanes without a ray stay done.
  alignas(kAlign) float        m_TEnter[kLanes] = {}, m_TExit[kLanes] = {};
  alignas(kAlign) float        m_FirstLattice[kLanes] = {}; // as float: exact below 2^24
  alignas(kAlign) int          m_Done[kLanes];
  std::array<IndexRay, kLanes> m_IndexRays{};
  long long                    m_FirstK = std::numeric_limits<long long>::max();
  Floats                       m_A[3], m_B[3], m_Enter, m_Exit, m_First;
  // Shading: the physical ray directions, and the physical gradient per unit of a central
  // difference along each index axis.
  Floats                       m_View[3];
  float                        m_Difference[3][3];
  Lattices                     m_Lattices;    // adaptive sampling only
  RayCaster::SpacingCounts     m_BySpacing{}; // adaptive sampling only
};

template <typename TLanes, bool kAdaptive>
TFAD_PACKET_TARGET void
PacketMarch<TLanes, kAdaptive>::EnterLanes(const Ray * rays)
{
  alignas(kAlign) float a[3][kLanes] = {}, b[3][kLanes] = {};
  for (int lane = 0; lane < kLanes; ++lane)
  {
    double enter = 0, exit = 0;
    m_Done[lane] = -1;
    if (std::size_t(lane) >= m_Count || !m_Caster.Enter(rays[lane], m_IndexRays[std::size_t(lane)], enter, exit))
    {
      continue;
    }
    m_Done[lane] = 0;
    const IndexRay & ray = m_IndexRays[std::size_t(lane)];
    const glm::dvec3 start = ray.At(enter);
    for (int axis = 0; axis < 3; ++axis)
    {
      a[axis][lane] = float(start[axis]);
      b[axis][lane] = float(ray.b[axis]);
    }
    m_TEnter[lane] = float(enter);
    m_TExit[lane] = float(exit);
    const long long first = LatticeBelow(enter, m_Step) + 1;
    m_FirstLattice[lane] = float(first);
    m_FirstK = std::min(m_FirstK, first);
  }
  for (int lane = 0; lane < kLanes && kAdaptive; ++lane)
  {
    m_Lattices.next[lane] = m_FirstLattice[lane];
    m_Lattices.stride[lane] = 1;
    m_Lattices.pastFace[lane] = std::numeric_limits<float>::infinity();
    m_Lattices.landing[lane] = -1;
    if (m_Done[lane] == 0)
    {
      // As one ray: the first lattice point the entry's block samples.
      EnterBlock(lane, double(m_TEnter[lane]));
      ++m_BySpacing[std::size_t(__builtin_ctz(unsigned(m_Lattices.stride[lane])))]; // the entry's sample
      const float first = m_FirstLattice[lane], stride = m_Lattices.stride[lane];
      m_Lattices.next[lane] = std::max(first, std::min(std::ceil(first / stride) * stride, m_Lattices.pastFace[lane]));
    }
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    m_A[axis] = Load(a[axis]);
    m_B[axis] = Load(b[axis]);
  }
  m_Enter = Load(m_TEnter);
  m_Exit = Load(m_TExit);
  m_First = Load(m_FirstLattice);
}

template <typename TLanes, bool kAdaptive>
TFAD_PACKET_TARGET void
PacketMarch<TLanes, kAdaptive>::SetUpShading(const Ray * rays)
{
  alignas(kAlign) float direction[3][kLanes] = {};
  for (std::size_t lane = 0; lane < m_Count; ++lane)
  {
    for (int c = 0; c < 3; ++c)
    {
      direction[c][lane] = float(rays[lane].direction[c]);
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    m_View[c] = Load(direction[c]);
  }
  const ImageGeometry & geometry = m_Caster.m_Geometry;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int c = 0; c < 3; ++c)
    {
      m_Difference[axis][c] = float(0.5 * geometry.axes[std::size_t(axis)][c] / geometry.spacing[axis]);
    }
  }
}

template <typename TLanes, bool kAdaptive>
TFAD_PACKET_TARGET void
PacketMarch<TLanes, kAdaptive>::Run(float * const * pixels)
{
  if (m_FirstK == std::numeric_limits<long long>::max())
  {
    return;
  }
  Lanes lanes{};
  lanes.finished = NonZero(LoadInts(m_Done));
  lanes.k = m_FirstK;
  // Two samples in flight: the next lattice point's volume reads are issued before this one is
  // classified and composited, so that their latency overlaps that work (the march is bound by
  // the gathers' latency, one sample's chain after the other's).
  Fetched fetched[2];
  Fetch(m_Enter, fetched[0]);
  lanes.previous = m_Tables.Prepare(fetched[0].value);
  lanes.tPrevious = m_Enter;
  int now = 0;
  Fetch(Lattice(lanes.k), fetched[now]);
  std::uint64_t samples = kLanes - Count(lanes.finished);
  while (Bits(lanes.finished) != kAllLanes)
  {
    const Mask      started = Le(m_First, Set(float(lanes.k)));
    const Mask      due = kAdaptive ? Eq(Load(m_Lattices.next), Set(float(lanes.k))) : started;
    const Mask      active = AndNot(lanes.finished, due);
    const Floats    t = Lattice(lanes.k);
    const Fetched & sample = fetched[now];
    if constexpr (kAdaptive)
    {
      Advance(active, lanes.k, sample.cell);
      CountBySpacing(active);
    }
    const long long next = NextK(lanes.k, lanes.finished);
    Fetch(Lattice(next), fetched[now ^ 1]);
    now ^= 1;
    samples += Count(active);
    Composite(sample, m_Tables.Prepare(sample.value), t, active, lanes);
    lanes.k = next;
    if (!kAdaptive && m_Settings.emptySpaceSkipping) // adaptive lanes skip on their own (Advance)
    {
      samples += SkipEmptySpace(sample, started, lanes, fetched[now]);
    }
  }
  m_Caster.m_Samples += samples;
  m_Caster.AddBySpacing(m_BySpacing);
  alignas(kAlign) float out[4][kLanes];
  Store(lanes.red, out[0]);
  Store(lanes.green, out[1]);
  Store(lanes.blue, out[2]);
  Store(lanes.alpha, out[3]);
  for (std::size_t lane = 0; lane < m_Count; ++lane)
  {
    for (int c = 0; c < 4; ++c)
    {
      pixels[lane][c] = out[c][lane];
    }
  }
}

template <typename TLanes, bool kAdaptive>
TFAD_PACKET_TARGET void
PacketMarch<TLanes, kAdaptive>::Composite(const Fetched & sample, const PreparedLanes & value, Floats t, Mask active,
                                          Lanes & lanes)
{
  Segment segment = Classify(lanes.previous, value, Sub(t, lanes.tPrevious), active);
  if (m_Settings.shading)
  {
    Shade(sample, active, segment);
  }
  // Front to back.
  const Floats transparency = IfThenElseZero(active, Sub(Set(1.0f), lanes.alpha));
  lanes.red = MulAdd(transparency, segment.colour[0], lanes.red);
  lanes.green = MulAdd(transparency, segment.colour[1], lanes.green);
  lanes.blue = MulAdd(transparency, segment.colour[2], lanes.blue);
  lanes.alpha = MulAdd(transparency, segment.alpha, lanes.alpha);
  lanes.previous.value = IfThenElse(active, value.value, lanes.previous.value);
  lanes.previous.extinctionHigh = IfThenElse(active, value.extinctionHigh, lanes.previous.extinctionHigh);
  lanes.previous.extinctionRest = IfThenElse(active, value.extinctionRest, lanes.previous.extinctionRest);
  lanes.tPrevious = IfThenElse(active, t, lanes.tPrevious);
  const Mask ended = Or(Ge(t, m_Exit), Ge(lanes.alpha, Set(float(m_Settings.earlyTermination))));
  lanes.finished = Or(lanes.finished, And(active, ended));
}

template <typename TLanes, bool kAdaptive>
TFAD_PACKET_TARGET typename PacketMarch<TLanes, kAdaptive>::Segment
PacketMarch<TLanes, kAdaptive>::Classify(const PreparedLanes & front, const PreparedLanes & back, Floats length,
                                         Mask active) const
{
  // Pre-integrated, or the TF at the middle where front and back (nearly) agree.
  const Floats span = Sub(back.value, front.value);
  const Floats extinction =
    Add(Sub(back.extinctionHigh, front.extinctionHigh), Sub(back.extinctionRest, front.extinctionRest));
  const Mask flat = Lt(Abs(span), Set(1e-2f));
  const Mask moving = Gt(Abs(extinction), Set(1e-12f));
  Segment    segment{ Zero(), { Zero(), Zero(), Zero() } };
  if (Bits(And(moving, active)) != 0)
  {
    segment.alpha = IfThenElseZero(moving, OpacityOf(Mul(Div(extinction, span), length)));
    const Floats scale = IfThenElseZero(moving, Div(segment.alpha, extinction));
    Floats       frontIntegral[3], backIntegral[3];
    m_Tables.ColourIntegral(front.value, frontIntegral);
    m_Tables.ColourIntegral(back.value, backIntegral);
    for (int c = 0; c < 3; ++c)
    {
      segment.colour[c] = Mul(Sub(backIntegral[c], frontIntegral[c]), scale);
    }
  }
  if (Bits(And(flat, active)) != 0)
  {
    Floats pointColour[3], tau;
    m_Tables.PointAt(Mul(Set(0.5f), Add(back.value, front.value)), pointColour, tau);
    const Floats pointAlpha = OpacityOf(Mul(tau, length));
    for (int c = 0; c < 3; ++c)
    {
      segment.colour[c] = IfThenElse(flat, Mul(pointColour[c], pointAlpha), segment.colour[c]);
    }
    segment.alpha = IfThenElse(flat, pointAlpha, segment.alpha);
  }
  return segment;
}

template <typename TLanes, bool kAdaptive>
TFAD_PACKET_TARGET void
PacketMarch<TLanes, kAdaptive>::Shade(const Fetched & sample, Mask active, Segment & segment)
{
  const Mask lit = And(active, Gt(segment.alpha, Zero()));
  if (Bits(lit) == 0)
  {
    return;
  }
  // A headlight, as the one-ray march: central differences of the interpolated volume.
  m_Caster.m_Gradients += Count(lit);
  const Floats        one = Set(1.0f);
  alignas(kAlign) int scratch[kLanes];
  Floats              gradient[3] = { Zero(), Zero(), Zero() };
  const Floats        at[3] = { sample.position[0], sample.position[1], sample.position[2] };
  for (int axis = 0; axis < 3; ++axis)
  {
    Floats up[3] = { at[0], at[1], at[2] }, down[3] = { at[0], at[1], at[2] };
    up[axis] = Add(at[axis], one);
    down[axis] = Sub(at[axis], one);
    const Floats d = Sub(m_Volume.Sample(up[0], up[1], up[2], scratch), m_Volume.Sample(down[0], down[1], down[2], scratch));
    for (int c = 0; c < 3; ++c)
    {
      gradient[c] = MulAdd(d, Set(m_Difference[axis][c]), gradient[c]);
    }
  }
  const Floats norm = Sqrt(MulAdd(gradient[0], gradient[0], MulAdd(gradient[1], gradient[1], Mul(gradient[2], gradient[2]))));
  const Mask   shaded = And(lit, Gt(norm, Set(float(RayCaster::kFlatGradient))));
  const Floats along = MulAdd(gradient[0], m_View[0], MulAdd(gradient[1], m_View[1], Mul(gradient[2], m_View[2])));
  const Floats cosine = Div(Abs(along), Max(norm, Set(float(RayCaster::kFlatGradient))));
  const Lighting & light = m_Settings.lighting;
  const Floats     shade = MulAdd(Set(float(light.diffuse)), cosine, Set(float(light.ambient)));
  // cosine^power for a whole power, by squaring (RenderWith sends other powers one ray at a time).
  Floats raised = one, square = cosine;
  for (auto power = static_cast<unsigned long>(light.specularPower); power > 0; power >>= 1)
  {
    raised = (power & 1) ? Mul(raised, square) : raised;
    square = Mul(square, square);
  }
  const Floats specular = Mul(Mul(Set(float(light.specular)), raised), segment.alpha);
  for (int c = 0; c < 3; ++c)
  {
    segment.colour[c] = IfThenElse(shaded, MulAdd(segment.colour[c], shade, specular), segment.colour[c]);
  }
}

template <typename TLanes, bool kAdaptive>
TFAD_PACKET_TARGET unsigned
PacketMarch<TLanes, kAdaptive>::SkipEmptySpace(const Fetched & sample, Mask started, Lanes & lanes, Fetched & inFlight)
{
  const Mask     moved = AndNot(lanes.finished, started);
  const unsigned running = Bits(moved);
  if (running == 0)
  {
    return 0;
  }
  const long long target = EmptyUntil(sample, running, lanes.finished, lanes.k);
  if (target < lanes.k || target == std::numeric_limits<long long>::max())
  {
    return 0;
  }
  lanes.k = target;
  const Floats jump = Lattice(lanes.k);
  Fetched      at;
  Fetch(jump, at);
  const PreparedLanes landed = m_Tables.Prepare(at.value);
  lanes.previous.value = IfThenElse(moved, landed.value, lanes.previous.value);
  lanes.previous.extinctionHigh = IfThenElse(moved, landed.extinctionHigh, lanes.previous.extinctionHigh);
  lanes.previous.extinctionRest = IfThenElse(moved, landed.extinctionRest, lanes.previous.extinctionRest);
  lanes.tPrevious = IfThenElse(moved, jump, lanes.tPrevious);
  lanes.k = NextK(lanes.k, lanes.finished);
  Fetch(Lattice(lanes.k), inFlight); // the sample in flight was for the lattice point before the jump
  return unsigned(__builtin_popcount(running));
}

template <typename TLanes, bool kAdaptive>
TFAD_PACKET_TARGET void
PacketMarch<TLanes, kAdaptive>::Advance(Mask moved, long long k, const int * cell)
{
  const Floats here = Set(float(k));
  const Mask   crossed = And(moved, Ge(here, Load(m_Lattices.pastFace)));
  for (unsigned lanes = Bits(crossed); lanes != 0; lanes &= lanes - 1)
  {
    const int lane = __builtin_ctz(lanes);
    EnterBlock(lane, std::min(double(k) * m_Step, double(m_TExit[lane])));
  }
  // The stride's next multiple after k, unless the face comes first; never before k + 1.
  const Floats after = Add(here, Set(1.0f)), stride = Load(m_Lattices.stride);
  const Floats multiple = Mul(Ceil(Div(after, stride)), stride);
  const Floats next = Max(after, Min(multiple, Load(m_Lattices.pastFace)));
  Store(IfThenElse(moved, next, Load(m_Lattices.next)), m_Lattices.next);
  if (!m_Settings.emptySpaceSkipping)
  {
    return;
  }
  const auto & cells = m_Caster.m_Cells;
  for (unsigned lanes = Bits(moved); lanes != 0; lanes &= lanes - 1)
  {
    const int  lane = __builtin_ctz(lanes);
    const auto c = std::size_t(cell[lane]);
    if (!m_Caster.m_EmptyCell[c] || m_Lattices.landing[lane] == float(k))
    {
      continue;
    }
    const double exit = double(m_TExit[lane]);
    const double leave = m_Caster.LeaveEmpty(m_IndexRays[std::size_t(lane)],
                                             { c % cells[0], (c / cells[0]) % cells[1], c / (cells[0] * cells[1]) });
    const long long last = LatticeBelow(std::min(leave, exit), m_Step);
    if (last > k && double(last) * m_Step < exit && float(last) > m_Lattices.next[lane])
    {
      m_Lattices.next[lane] = m_Lattices.landing[lane] = float(last);
    }
  }
}

template <typename TLanes, bool kAdaptive>
void
PacketMarch<TLanes, kAdaptive>::EnterBlock(int lane, double t)
{
  // As the one-ray march locates a point (RayCaster::Locate): in double, clamped into the volume.
  const IndexRay &                 ray = m_IndexRays[std::size_t(lane)];
  const double                     exit = double(m_TExit[lane]);
  const glm::dvec3                 p = ray.At(t);
  const auto &                     cells = m_Caster.m_Cells;
  const std::array<std::size_t, 3> blocks{ (cells[0] + 1) / 2, (cells[1] + 1) / 2, (cells[2] + 1) / 2 };
  std::array<std::size_t, 3>       box{};
  for (std::size_t axis = 0; axis < 3; ++axis)
  {
    const double voxel = std::min(std::max(p[int(axis)], 0.0), double(m_Caster.m_Geometry.size[axis] - 1));
    box[axis] = std::size_t(voxel) / kBlockSide;
  }
  const double leave = ray.Leave(box, kBlockSide, blocks);
  m_Lattices.stride[lane] = float(m_Caster.m_Interblock->Spacing((box[2] * blocks[1] + box[1]) * blocks[0] + box[0]));
  m_Lattices.pastFace[lane] = leave < exit ? float(LatticeBelow(leave, m_Step) + 1) : std::numeric_limits<float>::infinity();
}

template <typename TLanes, bool kAdaptive>
TFAD_PACKET_TARGET long long
PacketMarch<TLanes, kAdaptive>::NextK(long long k, Mask finished) const
{
  if constexpr (!kAdaptive)
  {
    return k + 1;
  }
  // The smallest next point of the lanes still marching.
  const float earliest =
    MinOfLanes(IfThenElse(finished, Set(std::numeric_limits<float>::infinity()), Load(m_Lattices.next)));
  return earliest == std::numeric_limits<float>::infinity() ? k + 1 : static_cast<long long>(earliest);
}

template <typename TLanes, bool kAdaptive>
TFAD_PACKET_TARGET long long
PacketMarch<TLanes, kAdaptive>::EmptyUntil(const Fetched & sample, unsigned running, Mask finished, long long k) const
{
  const auto &   cells = m_Caster.m_Cells;
  const unsigned finishedLanes = Bits(finished);
  long long      target = std::numeric_limits<long long>::max();
  for (int lane = 0; lane < kLanes && target >= k; ++lane)
  {
    if (!(running >> lane & 1u))
    {
      if (!m_Done[lane] && !((finishedLanes >> lane) & 1u))
      {
        target = std::min(target, static_cast<long long>(m_FirstLattice[lane]) - 1); // waiting to start
      }
      continue;
    }
    const auto cell = std::size_t(sample.cell[lane]);
    if (!m_Caster.m_EmptyCell[cell])
    {
      return std::numeric_limits<long long>::min();
    }
    const std::array<std::size_t, 3> c{ cell % cells[0], (cell / cells[0]) % cells[1], cell / (cells[0] * cells[1]) };
    const double leave = std::min(m_Caster.LeaveEmpty(m_IndexRays[std::size_t(lane)], c), double(m_TExit[lane]));
    target = std::min(target, LatticeBelow(leave, m_Step));
  }
  return target;
}

template <typename TLanes, bool kAdaptive>
TFAD_PACKET_TARGET void
PacketMarch<TLanes, kAdaptive>::RunExtremum(float * const * pixels)
{
  if (m_FirstK == std::numeric_limits<long long>::max())
  {
    return;
  }
  const bool maximum = m_Settings.compositing == Compositing::Maximum;
  Mask       finished = NonZero(LoadInts(m_Done));
  Fetched    sample;
  Fetch(m_Enter, sample);
  Floats        extreme = sample.value;
  std::uint64_t samples = kLanes - Count(finished);
  if (m_Settings.emptySpaceSkipping)
  {
    extreme = CoarseExtremes(extreme, finished, maximum, samples);
  }
  for (long long k = m_FirstK; Bits(finished) != kAllLanes; ++k)
  {
    const Mask   active = AndNot(finished, Le(m_First, Set(float(k))));
    const Floats t = Lattice(k);
    Fetch(t, sample);
    if (m_Settings.emptySpaceSkipping && Bits(active) != 0 && Bits(AndNot(Beaten(sample.cell, extreme, maximum), active)) == 0)
    {
      unsigned        ending = 0;
      const long long target = BeatenUntil(sample, Bits(active), extreme, maximum, k, ending);
      if (target >= k)
      {
        finished = Or(finished, FromBits(ending));
        k = target; // on to the lattice point after it
        continue;
      }
    }
    extreme = IfThenElse(active, maximum ? Max(extreme, sample.value) : Min(extreme, sample.value), extreme);
    samples += Count(active);
    finished = Or(finished, And(active, Ge(t, m_Exit)));
  }
  m_Caster.m_Samples += samples;
  alignas(kAlign) float extremes[kLanes];
  Store(extreme, extremes);
  for (std::size_t lane = 0; lane < m_Count; ++lane)
  {
    if (!m_Done[lane])
    {
      m_Caster.ProjectionPixel(extremes[lane], pixels[lane]);
    }
  }
}

template <typename TLanes, bool kAdaptive>
TFAD_PACKET_TARGET Floats
PacketMarch<TLanes, kAdaptive>::CoarseExtremes(Floats extreme, Mask finished, bool maximum, std::uint64_t & samples) const
{
  constexpr long long kCoarse = 32; // as CoarseExtreme
  Fetched             sample;
  for (long long k = m_FirstK;; k += kCoarse)
  {
    const Floats t = Set(float(double(k) * m_Step));
    const Mask   before = AndNot(finished, Lt(t, m_Exit));
    if (Bits(before) == 0)
    {
      return extreme;
    }
    const Mask on = And(before, Le(m_First, Set(float(k))));
    Fetch(Min(t, m_Exit), sample);
    extreme = IfThenElse(on, maximum ? Max(extreme, sample.value) : Min(extreme, sample.value), extreme);
    samples += Count(on);
  }
}

template <typename TLanes, bool kAdaptive>
TFAD_PACKET_TARGET Mask
PacketMarch<TLanes, kAdaptive>::Beaten(const int * cell, Floats extreme, bool maximum) const
{
  // A cell's range as two ints (ValueRange: low, high); the far end is the one past the extreme.
  static_assert(sizeof(RayCaster::ValueRange) == 2 * sizeof(int), "ranges are gathered as pairs of ints");
  const Ints   c = LoadInts(cell);
  const auto * ranges = reinterpret_cast<const int *>(m_Caster.m_CellRange.data());
  const Floats far = ToFloats(Gather(ranges, Add(Add(c, c), SetInts(maximum ? 1 : 0))));
  const Mask   byValue = maximum ? Le(far, extreme) : Ge(far, extreme);
  // RayCaster::TransparentBetween in the lanes: no opaque TF entry from the low value's to the high one's.
  const Floats low = maximum ? extreme : far, high = maximum ? far : extreme;
  const Floats tableLow = Set(float(m_Caster.m_Table.Low()));
  const Ints   last = SetInts(int(m_Caster.m_Table.Entries().size()) - 1);
  const auto   entry = [&](Floats value) TFAD_PACKET_TARGET { return Min(Truncate(Max(Sub(value, tableLow), Zero())), last); };
  const auto * opaqueBefore = reinterpret_cast<const int *>(m_Caster.m_OpaqueBefore.data());
  const Ints   past = Min(Add(entry(high), SetInts(1)), last);
  return Or(byValue, Eq(Gather(opaqueBefore, Add(past, SetInts(1))), Gather(opaqueBefore, entry(low))));
}

template <typename TLanes, bool kAdaptive>
TFAD_PACKET_TARGET long long
PacketMarch<TLanes, kAdaptive>::BeatenUntil(const Fetched & sample, unsigned running, Floats extreme, bool maximum,
                                            long long k, unsigned & ending) const
{
  alignas(kAlign) float extremes[kLanes];
  Store(extreme, extremes);
  const auto & cells = m_Caster.m_Cells;
  const auto & macros = m_Caster.m_Macros;
  long long    target = std::numeric_limits<long long>::max();
  double       leaves[kLanes] = {};
  for (int lane = 0; lane < kLanes; ++lane)
  {
    if (!(running >> lane & 1u))
    {
      if (!m_Done[lane] && m_FirstLattice[lane] > float(k))
      {
        target = std::min(target, static_cast<long long>(m_FirstLattice[lane]) - 1); // waiting to start
      }
      continue;
    }
    const auto                       cell = std::size_t(sample.cell[lane]);
    const std::array<std::size_t, 3> c{ cell % cells[0], (cell / cells[0]) % cells[1], cell / (cells[0] * cells[1]) };
    const IndexRay &                 ray = m_IndexRays[std::size_t(lane)];
    double                           leave = ray.Leave(c, RayCaster::kCellSide, cells);
    const std::array<std::size_t, 3> macro{ c[0] / RayCaster::kMacroCells, c[1] / RayCaster::kMacroCells,
                                            c[2] / RayCaster::kMacroCells };
    if (m_Caster.Beaten(m_Caster.m_MacroRange[(macro[2] * macros[1] + macro[1]) * macros[0] + macro[0]], extremes[lane],
                        maximum))
    {
      leave = std::max(leave, ray.Leave(macro, RayCaster::kCellSide * RayCaster::kMacroCells, macros));
    }
    leaves[lane] = leave;
    target = std::min(target, LatticeBelow(std::min(leave, double(m_TExit[lane])), m_Step));
  }
  // A lane whose exit lies in its beaten space ends there, if the jump reaches its exit.
  for (unsigned lanes = running; lanes != 0; lanes &= lanes - 1)
  {
    const int lane = __builtin_ctz(lanes);
    const double exit = double(m_TExit[lane]);
    ending |= (leaves[lane] >= exit && double(target + 1) * m_Step >= exit ? 1u : 0u) << lane;
  }
  return target;
}

TFAD_PACKET_TARGET void
MarchPacket(const RayCaster & caster, const Ray * rays, std::size_t count, float * const * pixels)
{
  if (caster.m_Interblock)
  {
    const PacketBlocks volume(*caster.m_Interblock, caster.m_Cells);
    if (caster.m_Settings.compositing != Compositing::Emission)
    {
      PacketMarch<PacketBlocks, false>(caster, volume, rays, count).RunExtremum(pixels);
    }
    else if (caster.m_Settings.adaptiveSampling)
    {
      PacketMarch<PacketBlocks, true>(caster, volume, rays, count).Run(pixels);
    }
    else
    {
      PacketMarch<PacketBlocks, false>(caster, volume, rays, count).Run(pixels);
    }
  }
  else
  {
    const PacketVolume volume(*caster.m_Trilinear, caster.m_Geometry.size, caster.m_Cells);
    PacketMarch<PacketVolume, false> march(caster, volume, rays, count); // one lattice at full resolution
    if (caster.m_Settings.compositing != Compositing::Emission)
    {
      march.RunExtremum(pixels);
    }
    else
    {
      march.Run(pixels);
    }
  }
}

} // namespace tfad::TFAD_PACKET_LANES
