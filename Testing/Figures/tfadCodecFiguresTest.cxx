// The codec's figures that do not depend on timing, as docs/Results.md quotes them: the lossless
// ratios of TFAD, CharLS, OpenJPEG and OpenJPH on the volumes it names, and what context modelling and
// the transform allow on philips-s2010 (tfadCodingCeiling).
#include "tfadBenchmarkVolumes.h"
#include "tfadCommandLineTestSupport.h"
#include "tfadDocumentedFigures.h"
#include "tfadPrerequisite.h"
#include "tfadReferenceCodecs.h"
#include "tfadTestFolder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

namespace fs = std::filesystem;
using tfad::test::ExpectStated;
using tfad::test::Fixed;

namespace
{
using tfad::benchmarks::BenchmarkVolume;

/** Lossless bytes of every slice of `v` under `encode`, as a DICOM file would store them. */
template <typename TEncode>
std::size_t
SliceBytes(const BenchmarkVolume & v, TEncode encode)
{
  std::size_t total = 0;
  for (std::size_t k = 0; k < v.geometry.size[2]; ++k)
  {
    total += encode(v.voxels.data() + k * v.SliceVoxels(), std::uint32_t(v.geometry.size[0]),
                    std::uint32_t(v.geometry.size[1]))
               .size();
  }
  return total;
}

bool
RealCtPresent()
{
  return fs::exists(std::string(TFAD_SHARED_DATA_DIR) + "/dcm_qa_ct/philips-s2010");
}
} // namespace

class CodecFigures : public ::testing::TestWithParam<const char *>
{};

TEST_P(CodecFigures, LosslessRatiosAgainstCharLsOpenJpegAndOpenJph)
{
#ifdef TFAD_SANITIZED
  GTEST_SKIP() << "half a minute of JPEG 2000 coding: the Release run has it";
#endif
  if (!RealCtPresent())
  {
    TFAD_PREREQUISITE_MISSING("the shared real CT (" TFAD_SHARED_DATA_DIR "/dcm_qa_ct) is absent");
  }
  const BenchmarkVolume v = tfad::benchmarks::LoadBenchmarkVolumes({ GetParam() }, TFAD_SHARED_DATA_DIR).at(0);
  tfad::VolumeDescription description;
  description.geometry = v.geometry;
  const tfad::CompressionResult tfadResult = tfad::CompressVolume(
    v.voxels.data(), description, {}, (tfad::test::FreshTestFolder() / "volume.tfad").string());
  const double twelveBit = v.TwelveBitBytes();
  const double charls = twelveBit / double(SliceBytes(v, tfad::benchmarks::CharLsEncode));
  const double openjpeg = twelveBit / double(SliceBytes(v, tfad::benchmarks::OpenJpegEncode));
  const double openjph = twelveBit / double(SliceBytes(v, tfad::benchmarks::OpenJphEncode));
  // Ratios of lossless codecs only: the middle slice comes back from each, voxel for voxel.
  const std::int16_t *      middle = v.voxels.data() + v.geometry.size[2] / 2 * v.SliceVoxels();
  const auto                w = std::uint32_t(v.geometry.size[0]), h = std::uint32_t(v.geometry.size[1]);
  const std::vector<std::int16_t> original(middle, middle + v.SliceVoxels());
  std::vector<std::int16_t> decoded(v.SliceVoxels());
  tfad::benchmarks::CharLsDecode(tfad::benchmarks::CharLsEncode(middle, w, h), decoded.data());
  EXPECT_EQ(decoded, original) << "CharLS";
  tfad::benchmarks::OpenJpegDecode(tfad::benchmarks::OpenJpegEncode(middle, w, h), decoded.data());
  EXPECT_EQ(decoded, original) << "OpenJPEG";
  tfad::benchmarks::OpenJphDecode(tfad::benchmarks::OpenJphEncode(middle, w, h), decoded.data());
  EXPECT_EQ(decoded, original) << "OpenJPH";
  // The row of the table "Lossless ratios": | volume | TFAD (data alone) | CharLS | OpenJPEG | OpenJPH |
  ExpectStated("docs/Results.md", "| " + v.name + " | " + Fixed(twelveBit / double(tfadResult.CodedBytes()), 2) +
                                    " (" + Fixed(twelveBit / double(tfadResult.dataBytes), 2) + ") | " +
                                    Fixed(charls, 2) + " | " + Fixed(openjpeg, 2) + " | " + Fixed(openjph, 2) + " |");
}

INSTANTIATE_TEST_SUITE_P(Volumes, CodecFigures, ::testing::Values("philips-s2010", "philips-tilt-s3010", "abdomen"),
                         [](const auto & instance) {
                           std::string name = instance.param;
                           name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
                           return name;
                         });

TEST(CodecFigures, CodingCeilingOnPhilipsS2010)
{
  if (!RealCtPresent())
  {
    TFAD_PREREQUISITE_MISSING("the shared real CT (" TFAD_SHARED_DATA_DIR "/dcm_qa_ct) is absent");
  }
  const tfad::test::Result run = tfad::test::Shell(std::string(TFAD_CODING_CEILING) + " --volumes=philips-s2010");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  // Each line ends in bits a voxel and the ratio against 12 bits.
  const auto ratio = [&](const std::string & model) {
    const std::regex line(std::regex_replace(model, std::regex(R"([()^])"), R"(\$&)") + R"( +[0-9.]+ +([0-9.]+))");
    std::smatch      match;
    EXPECT_TRUE(std::regex_search(run.out, match, line)) << model << "\n" << run.out;
    return match.empty() ? 0.0 : std::stod(match[1]);
  };
  ExpectStated("docs/Results.md", "reaches " + Fixed(ratio("oracle: every neighbour (not causal), adapting in each block"), 2) +
                                    " on philips-s2010");
  ExpectStated("docs/Results.md", "(x and y levels only: " + Fixed(ratio("x and y only, 4 levels, 16^3 blocks"), 2) + ")");
  ExpectStated("docs/Results.md", "(whole slices: " + Fixed(ratio("whole slices, 2D, 6 levels (as OpenJPEG)"), 2) + ")");
}
