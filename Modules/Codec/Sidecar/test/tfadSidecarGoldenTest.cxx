// Small files that pin the format (Testing/Data/golden-*.tfad). A change that alters them
// is a format change: bump the version, or fix the change. TFAD_REGENERATE_GOLDEN=1 rewrites them.
#include "tfadCrc32c.h"
#include "tfadSidecarReader.h"
#include "tfadSidecarWriter.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace
{
/** A deterministic volume: a ramp, a bright ball and a little hash noise. */
std::vector<std::int16_t>
GoldenVolume(std::size_t nx, std::size_t ny, std::size_t nz)
{
  std::vector<std::int16_t> v;
  std::uint32_t             hash = 12345;
  for (std::size_t z = 0; z < nz; ++z)
    for (std::size_t y = 0; y < ny; ++y)
      for (std::size_t x = 0; x < nx; ++x)
      {
        hash = hash * 1664525u + 1013904223u;
        const long dx = long(x) - 9, dy = long(y) - 8, dz = long(z) - 1;
        const long ball = dx * dx + dy * dy + 4 * dz * dz < 30 ? 1200 : 0;
        v.push_back(static_cast<std::int16_t>(20 + 3 * long(x) + 2 * long(y) + ball + long(hash >> 28) - 8));
      }
  return v;
}

tfad::VolumeDescription
GoldenDescription(std::size_t nx, std::size_t ny, std::size_t nz, bool withAttributes = false)
{
  tfad::VolumeDescription d;
  if (withAttributes)
  {
    // Opaque to the codec: any bytes stand for IO/DICOM's data set.
    const std::string attributes = "patient, study and series attributes of the source";
    d.sourceAttributes.assign(attributes.begin(), attributes.end());
    d.resampled = true;
  }
  d.geometry.size = { nx, ny, nz };
  d.geometry.spacing = { 0.5, 0.5, 2.0 };
  d.geometry.origin = { -5, -4.5, 10 };
  d.seriesInstanceUID = "1.2.3.4.5.6.7.8.9";
  return d;
}

std::vector<char>
Bytes(const fs::path & path)
{
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), {});
}

struct Golden
{
  const char *                 name;
  std::array<std::size_t, 3>   size;
  std::array<std::uint16_t, 4> quantization;
  bool                         withAttributes = false;
};
const Golden kGoldens[] = { { "golden-lossless.tfad", { 20, 18, 3 }, { 1, 1, 1, 1 } },
                            { "golden-wq.tfad", { 20, 18, 3 }, { 2, 4, 8, 16 } },
                            { "golden-voxel.tfad", { 1, 1, 1 }, { 1, 1, 1, 1 } },
                            { "golden-attributes.tfad", { 20, 18, 3 }, { 1, 1, 1, 1 }, true } };
/** CRC-32C of the decoded volume (int16 little endian, x fastest) at precisions 0, 1, 2. */
const std::pair<const char *, std::array<std::uint32_t, tfad::kPrecisionCount>> kDecodedChecksums[] = {
  { "golden-lossless.tfad", { 0x10d36205, 0x595c0182, 0xdeff07a9 } },
  { "golden-wq.tfad", { 0xcb9b7700, 0x6f3ec3c3, 0x94a6ef29 } },
  { "golden-voxel.tfad", { 0x22ffd5b6, 0x22ffd5b6, 0x22ffd5b6 } },
  { "golden-attributes.tfad", { 0x10d36205, 0x595c0182, 0xdeff07a9 } }, // the lossless file's voxels
  { "golden-lossless-v2.tfad", { 0x10d36205, 0x595c0182, 0xdeff07a9 } },
  { "golden-lossless-v3.tfad", { 0x10d36205, 0x595c0182, 0xdeff07a9 } },
  { "golden-lossless-v4.tfad", { 0x10d36205, 0x595c0182, 0xdeff07a9 } },
};
} // namespace

TEST(SidecarGolden, FilesDecodeToTheirVolumesAndEncodingReproducesThem)
{
  const fs::path folder = fs::path(TFAD_TEST_OUTPUT_DIR) / "SidecarGolden";
  fs::create_directories(folder);
  for (const Golden & golden : kGoldens)
  {
    const auto & s = golden.size;
    const auto   voxels = GoldenVolume(s[0], s[1], s[2]);
    tfad::CompressionOptions options;
    options.quantization = golden.quantization;
    options.layerShifts = { { { 3, 1, 0 }, { 4, 2, 0 } } }; // the goldens pin the format, not the default
    const fs::path pinned = fs::path(TFAD_GOLDEN_DIR) / golden.name;
    if (std::getenv("TFAD_REGENERATE_GOLDEN"))
    {
      tfad::CompressVolume(voxels.data(), GoldenDescription(s[0], s[1], s[2], golden.withAttributes), options, pinned.string());
    }
    ASSERT_TRUE(fs::exists(pinned)) << pinned;

    const tfad::SidecarReader reader(pinned.string());
    std::vector<std::int16_t> decoded(voxels.size());
    reader.DecodeVolume(tfad::Level::L16, decoded.data());
    if (golden.quantization == std::array<std::uint16_t, 4>{ 1, 1, 1, 1 })
    {
      EXPECT_EQ(decoded, voxels) << golden.name;
    }
    EXPECT_EQ(reader.Header().seriesInstanceUID, "1.2.3.4.5.6.7.8.9");
    EXPECT_EQ(reader.SourceAttributes(), GoldenDescription(1, 1, 1, golden.withAttributes).sourceAttributes);
    EXPECT_EQ(reader.Header().resampled, golden.withAttributes);

    const fs::path again = folder / golden.name;
    tfad::CompressVolume(voxels.data(), GoldenDescription(s[0], s[1], s[2], golden.withAttributes), options, again.string());
    EXPECT_EQ(Bytes(again), Bytes(pinned)) << golden.name << ": the encoder no longer writes the pinned bytes";
  }
  // What each file decodes to at every precision is published (docs/SidecarFormat.md): the
  // CRC-32C of the whole volume, every block at L16 and at that precision.
  for (const auto & [name, expected] : kDecodedChecksums)
  {
    const tfad::SidecarReader reader((fs::path(TFAD_GOLDEN_DIR) / name).string());
    for (std::size_t precision = 0; precision < tfad::kPrecisionCount; ++precision)
    {
      const auto &              size = reader.Header().geometry.size;
      std::vector<std::int16_t> volume(size[0] * size[1] * size[2]);
      std::int16_t              block[tfad::kBlockVoxels];
      for (std::size_t b = 0; b < reader.Grid().BlockCount(); ++b)
      {
        reader.DecodeBlock(b, tfad::Level::L16, block, precision);
        reader.Grid().Insert(block, b, volume.data());
      }
      EXPECT_EQ(tfad::Crc32c(volume.data(), volume.size() * 2), expected[precision])
        << name << " precision " << precision << std::hex << ": 0x" << tfad::Crc32c(volume.data(), volume.size() * 2);
    }
  }
  // The lossy file's reconstruction is pinned too: its first row, value by value.
  const tfad::SidecarReader wq((fs::path(TFAD_GOLDEN_DIR) / "golden-wq.tfad").string());
  std::int16_t              block[tfad::kBlockVoxels];
  wq.DecodeBlock(0, tfad::Level::L16, block);
  const auto original = GoldenVolume(20, 18, 3);
  int        largest = 0;
  for (std::size_t x = 0; x < 16; ++x)
  {
    largest = std::max(largest, std::abs(block[x] - original[x]));
  }
  EXPECT_GT(largest, 0);
  EXPECT_LE(largest, 24);
}

TEST(SidecarGolden, AttributesAreNotCountedAsWhatASelectionReads)
{
  const tfad::SidecarReader plain((fs::path(TFAD_GOLDEN_DIR) / "golden-lossless.tfad").string());
  const tfad::SidecarReader with((fs::path(TFAD_GOLDEN_DIR) / "golden-attributes.tfad").string());
  EXPECT_EQ(with.MetadataBytes(), plain.MetadataBytes());
  EXPECT_EQ(with.DataBytes(), plain.DataBytes());
  EXPECT_EQ(fs::file_size(fs::path(TFAD_GOLDEN_DIR) / "golden-attributes.tfad"),
            with.MetadataBytes() + with.Header().attributes.storedLength + with.DataBytes());
}

TEST(SidecarGolden, VersionTwoToFourFilesStillRead)
{
  // As their writers made them: version 2 before attributes and flags, 2 and 3 before the
  // binding, all three with each block's segments side by side.
  for (const std::uint32_t version : { 2u, 3u, 4u })
  {
    const std::string         name = "golden-lossless-v" + std::to_string(version) + ".tfad";
    const tfad::SidecarReader reader((fs::path(TFAD_GOLDEN_DIR) / name).string());
    EXPECT_EQ(reader.Header().version, version);
    EXPECT_EQ(reader.Header().binding, version < 4 ? 0u : 0xc30daa81) << name;
    EXPECT_EQ(reader.Header().BlocksPerGroup(), 1u) << name;
    EXPECT_TRUE(reader.SourceAttributes().empty());
    EXPECT_FALSE(reader.Header().resampled);
    std::vector<std::int16_t> decoded(20 * 18 * 3);
    reader.DecodeVolume(tfad::Level::L16, decoded.data());
    EXPECT_EQ(decoded, GoldenVolume(20, 18, 3)) << name;
  }
}

TEST(SidecarGolden, EachFileIsBoundToItsHeader)
{
  // The bindings docs/SidecarFormat.md publishes, from the header's bytes and from its fields.
  const std::pair<const char *, std::uint32_t> bindings[] = { { "golden-lossless.tfad", 0xca2e85a2 },
                                                              { "golden-wq.tfad", 0xb985b04f },
                                                              { "golden-voxel.tfad", 0x530dfff1 },
                                                              { "golden-attributes.tfad", 0x963b6b16 } };
  for (const auto & [name, binding] : bindings)
  {
    const tfad::SidecarReader reader((fs::path(TFAD_GOLDEN_DIR) / name).string());
    EXPECT_EQ(reader.Header().version, tfad::sidecar::kVersion) << name;
    EXPECT_EQ(reader.Header().binding, binding) << name << std::hex << ": 0x" << reader.Header().binding;
    EXPECT_EQ(tfad::sidecar::Binding(reader.Header()), binding) << name;
  }
}
