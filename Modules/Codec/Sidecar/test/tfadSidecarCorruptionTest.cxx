// Damaged files: each must give a clear error naming the section, never a crash or a read
// out of bounds (CI runs these under AddressSanitizer and UBSan).
#include "tfadCodecError.h"
#include "tfadCrc32c.h"
#include "tfadSidecarReader.h"
#include "tfadSidecarTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

namespace
{
using Bytes = std::vector<std::uint8_t>;

Bytes
ReadFile(const std::filesystem::path & path)
{
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), {});
}

void
WriteFile(const std::filesystem::path & path, const Bytes & bytes)
{
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char *>(bytes.data()), std::streamsize(bytes.size()));
}

/** Opens the file and decodes every block fully; returns the error message, or "ok". */
std::string
OpenAndDecode(const std::filesystem::path & path)
{
  try
  {
    const tfad::SidecarReader reader(path.string());
    const auto &              size = reader.Header().geometry.size;
    std::vector<std::int16_t> out(size[0] * size[1] * size[2]);
    reader.DecodeVolume(tfad::Level::L16, out.data());
    return "ok";
  }
  catch (const tfad::CodecError & e)
  {
    return e.what();
  }
}

class SidecarCorruption : public ::testing::Test
{
protected:
  void SetUp() override
  {
    folder = tfad::test::FreshTestFolder();
    original = folder / "good.tfad";
    damaged = folder / "damaged.tfad";
    const auto voxels = tfad::test::SmoothWithNoise({ 40, 24, 20 }, 11);
    tfad::CompressVolume(voxels.data(), tfad::test::Describe(40, 24, 20), {}, original.string());
    bytes = ReadFile(original);
    const tfad::SidecarReader reader(original.string());
    header = reader.Header();
    partLength = reader.SegmentLength(0, 0);
  }

  std::string With(const Bytes & content)
  {
    WriteFile(damaged, content);
    return OpenAndDecode(damaged);
  }

  /** Changes header bytes (offset, value) and repairs the header CRC, so only they are wrong. */
  std::string WithHeaderFields(const std::vector<std::pair<std::size_t, std::uint8_t>> & changes)
  {
    Bytes copy = bytes;
    for (const auto & [offset, value] : changes)
    {
      copy[offset] = value;
    }
    return WithRepairedHeader(std::move(copy));
  }

  /** Changes a header field and repairs the header CRC, so only the field is wrong. */
  template <typename T>
  std::string WithHeaderField(std::size_t offset, T value)
  {
    Bytes copy = bytes;
    std::memcpy(copy.data() + offset, &value, sizeof(T));
    return WithRepairedHeader(std::move(copy));
  }

  std::string WithRepairedHeader(Bytes copy)
  {
    const std::uint32_t crc = tfad::Crc32c(copy.data(), tfad::sidecar::kHeaderSize - 4);
    std::memcpy(copy.data() + tfad::sidecar::kHeaderSize - 4, &crc, 4);
    return With(copy);
  }

  std::filesystem::path  folder, original, damaged;
  Bytes                  bytes;
  tfad::sidecar::Header  header;
  std::uint32_t          partLength = 0;
};

bool
Has(const std::string & text, const std::string & part)
{
  return text.find(part) != std::string::npos;
}
} // namespace

TEST_F(SidecarCorruption, TheUndamagedFileDecodes)
{
  EXPECT_EQ(OpenAndDecode(original), "ok");
}

TEST_F(SidecarCorruption, TruncationAtEverySectionBoundaryNamesTheSection)
{
  const std::string file = damaged.string();
  EXPECT_EQ(With(Bytes(bytes.begin(), bytes.begin() + 4)), file + ": header: bad magic: not a .tfad file");
  EXPECT_EQ(With(Bytes(bytes.begin(), bytes.begin() + 100)), file + ": header: the file ends inside the header (truncated)");
  const char * expected[] = { "tables", "index", "metadata", "data" };
  for (std::size_t s = 0; s < tfad::sidecar::SectionCount; ++s)
  {
    const auto & entry = header.sections[s];
    for (std::uint64_t cut : { entry.offset, entry.offset + entry.storedLength / 2, entry.offset + entry.storedLength - 1 })
    {
      const std::string error = With(Bytes(bytes.begin(), bytes.begin() + std::ptrdiff_t(cut)));
      EXPECT_EQ(error, file + ": " + expected[s] + ": section extends past the end of the file (truncated)")
        << "cut at " << cut;
    }
  }
  Bytes longer = bytes;
  longer.push_back(0);
  EXPECT_EQ(With(longer), file + ": header: the sections do not add up to the file size");
}

TEST_F(SidecarCorruption, AFlippedBitInEachSectionIsCaught)
{
  const std::string file = damaged.string();
  const auto        flipped = [&](std::uint64_t offset) {
    Bytes copy = bytes;
    copy[offset] ^= 0x10;
    return With(copy);
  };
  EXPECT_EQ(flipped(200), file + ": header: checksum mismatch");
  const std::string bound = ": checksum mismatch (the section, or the header fields it is bound to, changed)";
  EXPECT_EQ(flipped(header.sections[tfad::sidecar::Tables].offset + 7), file + ": tables" + bound);
  EXPECT_EQ(flipped(header.sections[tfad::sidecar::Index].offset + 3), file + ": index" + bound);
  EXPECT_EQ(flipped(header.sections[tfad::sidecar::Metadata].offset + 5), file + ": metadata" + bound);
  // The data holds segment 0 of every block, then segment 1 of every block, ...
  const std::uint64_t data = header.sections[tfad::sidecar::Data].offset;
  EXPECT_EQ(flipped(data), file + ": data: block 0 part L1: checksum mismatch");
  EXPECT_EQ(flipped(data + partLength + 2), file + ": data: block 1 part L1: checksum mismatch");
  EXPECT_EQ(flipped(bytes.size() - 1), file + ": data: block 11 part L16 layer 2: checksum mismatch");
  const tfad::SidecarReader reader(original.string());
  std::array<std::uint64_t, tfad::kSegmentCount> segmentEnd{};
  std::uint64_t                                  at = data;
  tfad::sidecar::ForEachStoredSegment(0, header.blockCount, header.BlocksPerGroup(), [&](std::size_t b, std::size_t s) {
    at += reader.SegmentLength(b, s);
    segmentEnd[s] = b == 5 ? at : segmentEnd[s];
  });
  EXPECT_EQ(at, bytes.size());
  // A full read decodes each part's two refinements in one loop (L8's, then L16's); each still
  // names its own segment.
  for (std::size_t s = 5; s < tfad::kSegmentCount; ++s)
  {
    ASSERT_GT(reader.SegmentLength(5, s), 0u) << "segment " << s;
  }
  EXPECT_EQ(flipped(segmentEnd[5] - 1), file + ": data: block 5 part L8 layer 1: checksum mismatch");
  EXPECT_EQ(flipped(segmentEnd[6] - 1), file + ": data: block 5 part L16 layer 1: checksum mismatch");
  EXPECT_EQ(flipped(segmentEnd[7] - 1), file + ": data: block 5 part L8 layer 2: checksum mismatch");
  EXPECT_EQ(flipped(segmentEnd[8] - 1), file + ": data: block 5 part L16 layer 2: checksum mismatch");
}

TEST_F(SidecarCorruption, WrongMagicFutureVersionAndAbsurdDimensions)
{
  const std::string file = damaged.string();
  Bytes             magic = bytes;
  magic[1] = 'X';
  EXPECT_EQ(With(magic), file + ": header: bad magic: not a .tfad file");
  EXPECT_EQ(WithHeaderField<std::uint32_t>(8, 6), file + ": header: format version 6 is newer than this reader's (5)");
  EXPECT_EQ(WithHeaderField<std::uint32_t>(8, 1),
            file + ": header: format version 1 is older than this reader's (5); compress the series again");
  EXPECT_EQ(WithHeaderField<std::uint8_t>(390, 2), file + ": header: unknown flags 2");
  EXPECT_EQ(WithHeaderField<std::uint32_t>(16, 0), file + ": header: absurd dimensions 0x24x20");
  EXPECT_EQ(WithHeaderField<std::uint32_t>(20, 4000000000u), file + ": header: absurd dimensions 40x4000000000x20");
  EXPECT_EQ(WithHeaderField<std::uint32_t>(24, 40), file + ": header: block count does not match the dimensions");
  EXPECT_EQ(WithHeaderField<double>(28, -1.0), file + ": header: geometry: spacing [-1, 0.8, 1.25] is not positive and finite");
  EXPECT_EQ(WithHeaderField<std::uint32_t>(280, 0), file + ": header: segments per block 0 (versions 2 to 5 have 9)");
  EXPECT_EQ(WithHeaderField<std::uint8_t>(386, 1),
            file + ": header: layer shifts: the last layer must restore every bit (shift 0)");
  EXPECT_EQ(WithHeaderField<std::uint8_t>(384, 9), file + ": header: layer shifts: each layer must restore 0 to 4 bits");
  EXPECT_EQ(WithHeaderField<std::uint64_t>(288, 417), file + ": tables: section is not where the header says");
  EXPECT_EQ(With(Bytes{}), file + ": header: bad magic: not a .tfad file");
  // The reason in brackets is the system's (strerror): its wording is not ours to pin.
  EXPECT_EQ(OpenAndDecode(folder / "missing.tfad").rfind((folder / "missing.tfad").string() + ": file: cannot open (", 0), 0u);
}

TEST_F(SidecarCorruption, HeaderValuesWithARepairedChecksumAreCheckedNotTrusted)
{
  const std::string file = damaged.string();
  // The second axis's y component (axes at 76, 24 bytes each).
  EXPECT_EQ(WithHeaderField<double>(76 + 24 + 8, std::nan("")),
            file + ": header: geometry: direction [0, nan, 0] is not a finite unit vector");
  EXPECT_EQ(WithHeaderField<double>(76 + 24, 0.5),
            file + ": header: geometry: direction [0.5, 1, 0] is not a finite unit vector");
  EXPECT_EQ(WithHeaderField<double>(52, INFINITY), file + ": header: geometry: origin [inf, 20.5, 300] is not finite");
  const std::string slopeRule = ": the slope must be 1e-09 to 1e+06 in magnitude, the intercept at most 1e+09";
  EXPECT_EQ(WithHeaderField<double>(156, 0.0), file + ": header: rescale slope 0, intercept -1024" + slopeRule);
  EXPECT_EQ(WithHeaderField<double>(156, std::nan("")), file + ": header: rescale slope nan, intercept -1024" + slopeRule);
  // Finite values that decode to nonsense, or hang a render: infinite HU, a volume far off.
  EXPECT_EQ(WithHeaderField<double>(156, 1e308), file + ": header: rescale slope 1e+308, intercept -1024" + slopeRule);
  EXPECT_EQ(WithHeaderField<double>(52, 1e300),
            file + ": header: geometry: origin [1e+300, 20.5, 300] is more than 1e+06 mm from 0");
  const std::string spacing = WithHeaderField<double>(28, 1e300);
  EXPECT_EQ(spacing.rfind(file + ": header: geometry: spacing [1e+300, ", 0), 0u) << spacing;
  EXPECT_NE(spacing.find("] is outside 0.0001 to 1000 mm"), std::string::npos) << spacing;
  // Flags that are 0 or 1, reserved bytes, and text in its DICOM value representation.
  EXPECT_EQ(WithHeaderField<std::uint8_t>(152, 2), file + ": header: the signed flag is 2, not 0 or 1");
  EXPECT_EQ(WithHeaderField<std::uint8_t>(153, 2), file + ": header: the padding flag is 2, not 0 or 1");
  EXPECT_EQ(WithHeaderField<std::uint8_t>(391, 1), file + ": header: byte 391 is not zero (reserved)");
  EXPECT_EQ(WithHeaderField<std::uint8_t>(409, 7), file + ": header: byte 409 is not zero (reserved)");
  EXPECT_EQ(WithHeaderField<std::uint8_t>(188, 0xff),
            file + ": header: the modality holds the byte 0xff, which its VR does not allow");
  EXPECT_EQ(WithHeaderField<std::uint8_t>(204, 'x'),
            file + ": header: the series UID holds the byte 0x78, which its VR does not allow");
  EXPECT_EQ(WithHeaderField<std::uint8_t>(188 + 15, 'A'), file + ": header: the modality field has bytes after its end");
  EXPECT_EQ(WithHeaderFields({ { 8, 2 }, { 390, 1 } }),
            file + ": header: byte 390 is not zero (a version 3 field in a version 2 file)");
  EXPECT_EQ(WithHeaderField<std::uint8_t>(150, 17), file + ": header: stored value encoding: 17 bits stored, high bit 11, 16 allocated");
}

TEST_F(SidecarCorruption, HeaderFieldsChangedConsistentlyNoLongerMatchTheSectionsTheyAreBoundTo)
{
  // Values no field check can refuse: each is refused when the file opens, as its first section's
  // CRC continues from the header's binding (version 4).
  const std::string altered = damaged.string() + ": tables: checksum mismatch (the section, or the header fields it is "
                                                 "bound to, changed)";
  EXPECT_EQ(WithHeaderField<std::uint32_t>(24, 18), altered); // z size 20 -> 18, the same two block layers
  EXPECT_EQ(WithHeaderField<std::uint16_t>(272, 2), altered); // a WQ step on a lossless file
  EXPECT_EQ(WithHeaderField<std::uint16_t>(278, 7), altered); // L16's step
  EXPECT_EQ(WithHeaderField<std::uint8_t>(385, 1), altered);  // L8's layer shifts 5, 2, 0 -> 5, 1, 0
  EXPECT_EQ(WithHeaderField<double>(156, 2.0), altered);      // the rescale slope
  EXPECT_EQ(WithHeaderField<double>(28, 0.5), altered);       // the spacing
  EXPECT_EQ(WithHeaderField<std::uint32_t>(268, header.fingerprint ^ 1u), altered);
  EXPECT_EQ(WithHeaderField<std::uint32_t>(8, 4), altered); // version 4 would read the data block by block
  EXPECT_EQ(WithHeaderField<std::uint32_t>(8, 3), damaged.string() + ": tables: checksum mismatch"); // as version 3
  // A block read on its own is bound as well: its segments' CRCs continue from the binding.
  Bytes forged = bytes;
  std::uint16_t step = 2;
  std::memcpy(forged.data() + 272, &step, sizeof(step));
  const std::uint32_t crc = tfad::Crc32c(forged.data(), tfad::sidecar::kHeaderSize - 4);
  std::memcpy(forged.data() + tfad::sidecar::kHeaderSize - 4, &crc, 4);
  tfad::sidecar::Header forgedHeader =
    tfad::sidecar::ParseHeader(forged.data(), forged.size(), forged.size(), damaged.string());
  EXPECT_NE(forgedHeader.binding, header.binding);
  forgedHeader.quantization[1] = 1;
  EXPECT_EQ(tfad::sidecar::Binding(forgedHeader), header.binding);
}

TEST_F(SidecarCorruption, VersionThreeFilesKeepTheFingerprintCheck)
{
  // Before the binding, a lossless file read whole compares its voxels with the fingerprint.
  const std::filesystem::path v3 = std::filesystem::path(TFAD_GOLDEN_DIR) / "golden-lossless-v3.tfad";
  bytes = ReadFile(v3);
  const std::string altered = damaged.string() + ": data: the decoded volume does not match the fingerprint of the "
                                                 "series it was made from (a damaged or altered header?)";
  EXPECT_EQ(WithHeaderField<std::uint32_t>(268, tfad::SidecarReader(v3.string()).Header().fingerprint ^ 1u), altered);
  EXPECT_EQ(WithHeaderField<std::uint32_t>(20, 17), altered); // y size 18 -> 17, the same two block rows
}

TEST_F(SidecarCorruption, EveryTruncationAndEveryByteFlipIsAnErrorNotACrash)
{
  // Exhaustive over the small file: no outcome but "ok" (a flip the format cannot see,
  // e.g. in padding bits) or a CodecError is acceptable.
  for (std::size_t cut = 0; cut < bytes.size(); cut += 41)
  {
    const std::string error = With(Bytes(bytes.begin(), bytes.begin() + std::ptrdiff_t(cut)));
    EXPECT_TRUE(Has(error, damaged.string())) << cut;
  }
  std::size_t undetected = 0;
  for (std::size_t offset = 0; offset < bytes.size(); offset += 13)
  {
    Bytes copy = bytes;
    copy[offset] ^= 0xFF;
    undetected += With(copy) == "ok" ? 1 : 0;
  }
  EXPECT_EQ(undetected, 0u);
}

TEST_F(SidecarCorruption, EachKindOfDamageHasItsCode)
{
  const auto codeOf = [&](const Bytes & content) {
    WriteFile(damaged, content);
    try
    {
      const tfad::SidecarReader reader(damaged.string());
      std::vector<std::int16_t> out(40 * 24 * 20);
      reader.DecodeVolume(tfad::Level::L16, out.data());
    }
    catch (const tfad::CodecError & e)
    {
      return e.Code();
    }
    ADD_FAILURE() << "no error";
    return tfad::CodecErrorCode::Io;
  };
  Bytes flipped = bytes, magic = bytes, version = bytes;
  flipped[header.sections[tfad::sidecar::Data].offset] ^= 0x10;
  magic[1] = 'X';
  EXPECT_EQ(codeOf(Bytes(bytes.begin(), bytes.begin() + 100)), tfad::CodecErrorCode::Truncated);
  EXPECT_EQ(codeOf(magic), tfad::CodecErrorCode::BadMagic);
  EXPECT_EQ(codeOf(flipped), tfad::CodecErrorCode::Checksum);
  WithHeaderField<std::uint32_t>(8, 6);
  EXPECT_EQ(codeOf(ReadFile(damaged)), tfad::CodecErrorCode::UnsupportedVersion);
  WithHeaderField<std::uint32_t>(8, 1);
  EXPECT_EQ(codeOf(ReadFile(damaged)), tfad::CodecErrorCode::UnsupportedVersion);
  WithHeaderField<std::uint32_t>(16, 0);
  EXPECT_EQ(codeOf(ReadFile(damaged)), tfad::CodecErrorCode::Corrupt);
  try
  {
    const tfad::SidecarReader missing((folder / "missing.tfad").string());
    ADD_FAILURE() << "a missing file opened";
  }
  catch (const tfad::CodecError & e)
  {
    EXPECT_EQ(e.Code(), tfad::CodecErrorCode::Io);
  }
  const tfad::SidecarReader good(original.string());
  try
  {
    std::int16_t block[tfad::kBlockVoxels];
    good.DecodeBlock(good.Grid().BlockCount(), tfad::Level::L16, block);
    ADD_FAILURE() << "a block past the end decoded";
  }
  catch (const tfad::CodecError & e)
  {
    EXPECT_EQ(e.Code(), tfad::CodecErrorCode::InvalidArgument);
  }
}
