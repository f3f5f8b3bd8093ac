#include "tfadCoreInTissueSidecar.h"
#include "tfadLodSelector.h"
#include "tfadLodSelectorProbe.h"
#include "tfadSignificance.h"
#include "tfadTransferFunctionContent.h"
#include "tfadThreadCountScope.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace
{
/** The shared core-in-tissue volume, in this test's folder. */
std::string
SmallSidecar(const std::string & name, std::array<std::size_t, 3> size = { 48, 48, 32 })
{
  return tfad::test::CoreInTissueSidecar("LodSelector", name, size);
}

tfad::TransferFunction
Bone(double alpha = 0.6)
{
  return tfad::TransferFunction("dense", { { 300, 1, 0.4, 0.3 }, { 600, 1, 1, 1 } }, { { 200, 0 }, { 500, alpha } });
}
} // namespace

TEST(LodSelector, RecomputesOnlyWhatAChangeNeeds)
{
  const tfad::SidecarReader reader(SmallSidecar("cache.tfad"));
  tfad::LodSelector         selector(reader);
  tfad::SelectionRequest    request;
  request.transferFunction = Bone();
  request.ratio = 6;
  const auto counts = [&] {
    const auto & c = selector.StageCounts();
    return std::array<std::size_t, 3>{ c.significance, c.occlusion, c.queue };
  };
  const auto first = selector.Select(request);
  EXPECT_TRUE(first.occlusionUsed); // opacity 0.6 per mm: auto turns occlusion on
  EXPECT_EQ(counts(), (std::array<std::size_t, 3>{ 1, 1, 1 }));
  selector.Select(request);
  EXPECT_EQ(counts(), (std::array<std::size_t, 3>{ 1, 1, 1 })); // nothing changed, nothing recomputed
  request.ratio = 10;
  selector.Select(request);
  EXPECT_EQ(counts(), (std::array<std::size_t, 3>{ 1, 1, 2 })); // the queue only
  request.viewDirection = { 1, 0, 0 };
  selector.Select(request);
  EXPECT_EQ(counts(), (std::array<std::size_t, 3>{ 1, 2, 3 })); // occlusion and the queue
  request.transferFunction = Bone(0.1);
  const auto light = selector.Select(request);
  EXPECT_EQ(counts(), (std::array<std::size_t, 3>{ 2, 2, 4 })); // a low-opacity TF: occlusion off
  EXPECT_FALSE(light.occlusionUsed);
  request.viewDirection = { 0, 0, 1 };
  selector.Select(request);
  EXPECT_EQ(counts(), (std::array<std::size_t, 3>{ 2, 2, 4 })); // without occlusion the viewpoint is irrelevant
}

TEST(LodSelector, TargetRatioIsMetWithinOneBlockPart)
{
  const tfad::SidecarReader reader(SmallSidecar("ratio.tfad"));
  std::uint64_t             largestPart = 0;
  for (std::size_t b = 0; b < reader.Grid().BlockCount(); ++b)
    for (std::size_t part = 0; part < 5; ++part)
      largestPart = std::max<std::uint64_t>(largestPart, reader.PartLength(b, part));
  const double twelveBit = 48.0 * 48 * 32 * 1.5;
  for (tfad::LodScheme scheme : { tfad::LodScheme::Fast, tfad::LodScheme::HighQuality, tfad::LodScheme::ReconstructionError })
  {
    tfad::LodSelector      selector(reader);
    tfad::SelectionRequest request;
    request.scheme = scheme;
    request.transferFunction = Bone();
    request.occlusion = tfad::OcclusionMode::Off;
    request.ratio = 5;
    const auto outcome = selector.Select(request);
    const double budget = twelveBit / request.ratio;
    // Exact accounting: meta-data plus the selected prefixes.
    std::uint64_t bytes = reader.MetadataBytes();
    for (std::size_t b = 0; b < outcome.selection.levels.size(); ++b)
    {
      bytes += reader.PrefixLength(b, outcome.selection.levels[b], outcome.selection.precisions[b]);
    }
    EXPECT_EQ(outcome.bytes, bytes) << tfad::LodSchemeName(scheme);
    EXPECT_LE(double(outcome.bytes), budget) << tfad::LodSchemeName(scheme);
    if (outcome.note.empty())
    {
      EXPECT_LT(budget - double(outcome.bytes), 4.0 * double(largestPart)) << tfad::LodSchemeName(scheme);
    }
    EXPECT_NEAR(outcome.achievedRatio, twelveBit / double(outcome.bytes), 1e-9);
  }
}

TEST(LodSelector, HardCasesHaveDefinedResults)
{
  const tfad::SidecarReader reader(SmallSidecar("hard.tfad"));
  tfad::LodSelector         selector(reader);
  tfad::SelectionRequest    request;
  request.transferFunction = tfad::TransferFunction("none", { { 0, 1, 1, 1 } }, { { 0, 0 } });
  const auto none = selector.Select(request);
  EXPECT_EQ(none.selection.distribution[tfad::Level::Discarded], reader.Grid().BlockCount()); // everything discarded
  EXPECT_EQ(none.bytes, reader.MetadataBytes());
  request.transferFunction = tfad::TransferFunction("opaque", { { 0, 1, 1, 1 } }, { { 0, 1 } });
  const auto opaque = selector.Select(request);
  EXPECT_EQ(opaque.selection.distribution[tfad::Level::L1], reader.Grid().BlockCount()); // constant content: all at L1
  request.scheme = tfad::LodScheme::VirtuallyLossless;
  request.transferFunction = Bone();
  request.interpolationApron = false;
  const auto lossless = selector.Select(request);
  EXPECT_GT(lossless.selection.distribution[tfad::Level::L16], 0u);
  EXPECT_GT(lossless.selection.distribution[tfad::Level::Discarded], 0u); // the air is dropped
  // With the apron the air beside the bone is read (at the state its border needs) instead;
  // the blocks with content keep theirs.
  request.interpolationApron = true;
  const auto apron = selector.Select(request);
  EXPECT_LT(apron.selection.distribution[tfad::Level::Discarded], lossless.selection.distribution[tfad::Level::Discarded]);
  for (std::size_t b = 0; b < reader.Grid().BlockCount(); ++b)
  {
    if (lossless.selection.levels[b] != tfad::Level::Discarded)
    {
      EXPECT_EQ(apron.selection.StateOf(b), lossless.selection.StateOf(b)) << b;
    }
  }
  EXPECT_GT(apron.bytes, lossless.bytes);
  request.scheme = tfad::LodScheme::Full;
  EXPECT_EQ(selector.Select(request).selection.distribution[tfad::Level::L16], reader.Grid().BlockCount());
  request.scheme = tfad::LodScheme::Uniform;
  EXPECT_EQ(selector.Select(request).selection.distribution[tfad::Level::L8], reader.Grid().BlockCount());

  const tfad::SidecarReader one(SmallSidecar("one.tfad", { 10, 9, 7 }));
  tfad::LodSelector         single(one);
  request.scheme = tfad::LodScheme::HighQuality;
  request.ratio = 2;
  const auto outcome = single.Select(request);
  EXPECT_EQ(outcome.selection.levels.size(), 1u);
}

TEST(LodSelector, SameSelectionForAnyThreadCount)
{
  const tfad::SidecarReader reader(SmallSidecar("threads.tfad"));
  std::vector<std::vector<tfad::Level>> levels;
  for (unsigned threads : { 1u, 3u })
  {
    const tfad::test::ThreadCountScope scope(threads);
    for (tfad::LodScheme scheme : { tfad::LodScheme::Fast, tfad::LodScheme::HighQuality })
    {
      tfad::LodSelector      selector(reader);
      tfad::SelectionRequest request;
      request.scheme = scheme;
      request.transferFunction = Bone();
      request.ratio = 8;
      levels.push_back(selector.Select(request).selection.levels);
    }
  }
  EXPECT_EQ(levels[0], levels[2]);
  EXPECT_EQ(levels[1], levels[3]);
}

TEST(LodSelector, HQsOcclusionIsTheLightOfTheDecodedVoxels)
{
  // The dense core runs through both block layers along z, its front layer hiding the back one.
  // HQ weighs blocks by the light of the decoded voxels; at a budget that cannot make both core
  // blocks exact, the one in front is read at the finer state, whichever side the viewer is on.
  const tfad::SidecarReader reader(SmallSidecar("hq-occlusion.tfad"));
  const tfad::BlockGrid &   grid = reader.Grid();
  const std::size_t         front = 4, back = 4 + 9; // the core's blocks (1, 1, 0) and (1, 1, 1)
  tfad::LodSelector         selector(reader);
  tfad::SelectionRequest    request;
  request.scheme = tfad::LodScheme::HighQuality;
  request.transferFunction = Bone();
  request.occlusion = tfad::OcclusionMode::On;
  request.ratio = 20;
  const auto state = [](const tfad::SelectionOutcome & o, std::size_t b) { return tfad::StateIndex(o.selection.StateOf(b)); };
  request.viewDirection = { 0, 0, -1 };
  const auto fromAbove = selector.Select(request);
  request.viewDirection = { 0, 0, 1 };
  const auto fromBelow = selector.Select(request);
  EXPECT_GT(state(fromBelow, front), state(fromBelow, back));
  EXPECT_GT(state(fromAbove, back), state(fromAbove, front));

  const tfad::TransferFunctionContent content(request.transferFunction, reader.Header().encoding, 0, 4095);
  const tfad::StepOpacityTable        stepOpacity(content, request.renderStep);
  tfad::StepOpacityVolume             opacity(std::vector<bool>(grid.BlockCount(), true));
  for (std::size_t b = 0; b < grid.BlockCount(); ++b)
  {
    std::int16_t voxels[tfad::kBlockVoxels];
    reader.DecodeBlock(b, tfad::Level::L16, voxels);
    stepOpacity.Apply(voxels, opacity.Block(b));
  }
  // The weights are those of the decoded voxels (DecodedOcclusionWeights, tested against the
  // light through slabs in tfadOcclusionTest), not eq. 7's estimate from the meta-data (Fast's).
  const auto weights = tfad::DecodedOcclusionWeights(grid, reader.Header().geometry, opacity, { 0, 0, 1 },
                                                     tfad::OcclusionParameters{}.lightExponent, request.renderStep);
  EXPECT_LT(weights[back], weights[front]);
  EXPECT_EQ(tfad::LodSelectorProbe::WeightsOf(selector), weights);
  EXPECT_NE(tfad::LodSelectorProbe::WeightsOf(selector), tfad::OcclusionWeights(grid, reader.Header().geometry,
                                                           tfad::EstimateBlockOpacity(reader.Metadata(), content, request.renderStep),
                                                           { 0, 0, 1 }, {}, request.renderStep));
  const tfad::SelectionOutcome & expected = fromBelow;

  // A selector whose HQ significance was made without occlusion decodes the opacities when a
  // later request asks for occlusion, and gets the same weights and selection.
  tfad::LodSelector later(reader);
  request.occlusion = tfad::OcclusionMode::Off;
  later.Select(request);
  EXPECT_TRUE(tfad::LodSelectorProbe::WeightsOf(later).empty());
  request.occlusion = tfad::OcclusionMode::On;
  const auto afterwards = later.Select(request);
  EXPECT_EQ(later.StageCounts().significance, 1u);
  EXPECT_EQ(tfad::LodSelectorProbe::WeightsOf(later), weights);
  EXPECT_EQ(afterwards.selection.levels, expected.selection.levels);
  EXPECT_EQ(afterwards.selection.precisions, expected.selection.precisions);
}

TEST(LodSelector, HQBehindAnOpaqueLayerReadsOnlyTheLayer)
{
  // Three layers of 2 x 2 blocks along z, all of one noisy tissue that the TF makes opaque
  // within a few mm. Seen along +z, the layers behind the first get no light. At a budget of
  // exactly the first layer at L16 exact and the rest at L1, HQ with occlusion reads exactly
  // that: 4 blocks at L16 exact and 8 at L1. Without occlusion the same budget is spread over
  // all twelve.
  const auto directory = tfad::test::FreshTestFolder();
  std::vector<std::int16_t> voxels;
  for (std::size_t z = 0; z < 48; ++z)
    for (std::size_t y = 0; y < 32; ++y)
      for (std::size_t x = 0; x < 32; ++x)
      {
        voxels.push_back(static_cast<std::int16_t>(1024 + 500 + (x * 7 + y * 13 + z * 5) % 23));
      }
  tfad::VolumeDescription volume;
  volume.geometry.size = { 32, 32, 48 };
  tfad::CompressVolume(voxels.data(), volume, {}, (directory / "layers.tfad").string());
  const tfad::SidecarReader reader((directory / "layers.tfad").string());
  const tfad::TransferFunction tf("opaque", { { 500, 0.2, 0.4, 0.9 }, { 523, 1, 0.8, 0.3 } }, { { 400, 0 }, { 500, 0.95 } });
  std::uint64_t bytes = reader.MetadataBytes();
  for (std::size_t b = 0; b < 12; ++b)
  {
    bytes += b < 4 ? reader.PrefixLength(b, tfad::Level::L16) : reader.PrefixLength(b, tfad::Level::L1);
  }
  tfad::SelectionRequest request;
  request.scheme = tfad::LodScheme::HighQuality;
  request.transferFunction = tf;
  request.viewDirection = { 0, 0, 1 };
  request.ratio = tfad::TwelveBitBytes(voxels.size()) / (double(bytes) + 0.5);
  request.occlusion = tfad::OcclusionMode::On;
  tfad::LodSelector selector(reader);
  const auto        occluded = selector.Select(request).selection;
  for (std::size_t b = 0; b < 12; ++b)
  {
    const tfad::BlockState expected{ b < 4 ? tfad::Level::L16 : tfad::Level::L1, tfad::kExactPrecision };
    EXPECT_EQ(tfad::StateIndex(occluded.StateOf(b)), tfad::StateIndex(expected)) << "block " << b;
  }
  EXPECT_EQ(occluded.dataBytes + reader.MetadataBytes(), bytes);
  request.occlusion = tfad::OcclusionMode::Off;
  const auto  open = selector.Select(request).selection;
  std::size_t exact = 0, aboveL1 = 0;
  for (std::size_t b = 0; b < 12; ++b)
  {
    exact += open.levels[b] == tfad::Level::L16 && open.precisions[b] == tfad::kExactPrecision ? 1 : 0;
    aboveL1 += open.levels[b] != tfad::Level::L1 ? 1 : 0;
  }
  EXPECT_LT(exact, 4u);
  EXPECT_GT(aboveL1, 4u);
}

TEST(LodSelector, HQRefusesAVolumeBeyondTheMemoryLimit)
{
  const tfad::SidecarReader reader(SmallSidecar("hq-occlusion-limit.tfad"));
  tfad::LodSelector         selector(reader);
  tfad::SelectionRequest    request;
  request.scheme = tfad::LodScheme::HighQuality;
  request.transferFunction = Bone();
  request.occlusion = tfad::OcclusionMode::On;
  const auto errorOf = [&] {
    try
    {
      selector.Select(request);
    }
    catch (const std::runtime_error & e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  // The opacities of the 2 blocks with bone need 8 KiB; the 16 the TF leaves transparent are not stored.
  ::setenv("TFAD_MEMORY_LIMIT", "6K", 1);
  EXPECT_EQ(errorOf(), "HQ's occlusion (one byte per voxel) needs 8 KiB (2 x 4096 bytes), more than the memory "
                       "limit of 6 KiB (the machine's memory or address-space limit, or TFAD_MEMORY_LIMIT)");
  request.occlusion = tfad::OcclusionMode::Off; // without occlusion HQ needs no such volume, but its faces
  EXPECT_EQ(errorOf(), "HQ's exact block faces for two slabs needs 54 KiB (2 x 9 x 3072 bytes), more than the "
                       "memory limit of 6 KiB (the machine's memory or address-space limit, or TFAD_MEMORY_LIMIT)");
  ::unsetenv("TFAD_MEMORY_LIMIT");
  EXPECT_NO_THROW(selector.Select(request));
}

TEST(LodSelector, HighQualitySignificanceIsEveryBlocksOwnWithItsNeighboursFaces)
{
  // The selector decodes each block once and adds its +z face a slab later; the figures must be
  // those of HighQualitySignificance given every block's states and its neighbours' exact faces.
  // Three slabs of partial blocks, and a TF with content at every value, so that every block is read.
  const tfad::SidecarReader reader(SmallSidecar("hq.tfad", { 40, 36, 44 }));
  const tfad::TransferFunction everywhere("everywhere", { { -1000, 0, 0, 1 }, { 1500, 1, 0.5, 0 } },
                                          { { -1000, 0.05 }, { 1500, 0.9 } });
  tfad::LodSelector      selector(reader);
  tfad::SelectionRequest request;
  request.scheme = tfad::LodScheme::HighQuality;
  request.transferFunction = everywhere;
  selector.Select(request);
  const auto & significance = tfad::LodSelectorProbe::SignificanceOf(selector);

  const tfad::BlockGrid & grid = reader.Grid();
  const std::size_t       blocks = grid.BlockCount();
  ASSERT_EQ(blocks, 27u);
  int low = 32767, high = -32768;
  for (const tfad::BlockMetadata & m : reader.Metadata())
  {
    low = std::min<int>(low, m.minimum);
    high = std::max<int>(high, m.maximum);
  }
  const tfad::TransferFunctionContent content(everywhere, reader.Header().encoding, low, high);
  std::vector<tfad::BlockStates>      states(blocks);
  std::vector<tfad::BlockFaces>       exact(blocks);
  for (std::size_t b = 0; b < blocks; ++b)
  {
    ASSERT_NE(tfad::LodSelectorProbe::ClassesOf(selector)[b], tfad::BlockClass::NoContent) << b;
    reader.DecodeBlockStates(b, states[b]);
    tfad::FacesOf(states[b][tfad::kFullState].data(), exact[b]);
  }
  const auto & counts = grid.BlockCounts();
  for (std::size_t b = 0; b < blocks; ++b)
  {
    const auto            at = grid.BlockCoordinates(b);
    tfad::NeighbourFaces neighbours{};
    for (std::size_t f = 0; f < 6; ++f)
    {
      const std::size_t axis = f / 2, stride = axis == 0 ? 1 : axis == 1 ? counts[0] : counts[0] * counts[1];
      if (f % 2 ? at[axis] + 1 < counts[axis] : at[axis] > 0)
      {
        neighbours[f] = &exact[f % 2 ? b + stride : b - stride][f ^ 1];
      }
    }
    const tfad::Significance expected = tfad::HighQualitySignificance(states[b], grid.ValidExtent(b), content, neighbours);
    EXPECT_GT(expected[0], 0.0) << b;
    for (std::size_t n = 0; n < tfad::kReadStateCount; ++n)
    {
      EXPECT_EQ(significance[b][n], expected[n]) << "block " << b << ", state " << n; // the same sums, bit for bit
    }
  }
}
