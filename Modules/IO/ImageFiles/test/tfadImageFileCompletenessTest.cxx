#include "tfadImageFileCompleteness.h"

#include "tfadTestFolder.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace fs = std::filesystem;

namespace
{
constexpr std::uint64_t kVoxelBytes = 1000;

/** A NIfTI-1 file as bytes: 348-byte header, 4 bytes of extension flag, `voxels` bytes. */
std::vector<char>
Nifti(std::size_t voxels)
{
  std::vector<char> bytes(352 + voxels, 7);
  std::memset(bytes.data(), 0, 352);
  const std::int32_t headerSize = 348;
  const float        offset = 352;
  std::memcpy(bytes.data(), &headerSize, 4);
  std::memcpy(bytes.data() + 108, &offset, 4);
  return bytes;
}

void
Write(const fs::path & path, const std::vector<char> & bytes)
{
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

void
WriteGzip(const fs::path & path, const std::vector<char> & bytes)
{
  gzFile out = gzopen(path.string().c_str(), "wb");
  gzwrite(out, bytes.data(), unsigned(bytes.size()));
  gzclose(out);
}

std::string
ErrorOf(const fs::path & path)
{
  try
  {
    tfad::RequireCompleteImageFile(path.string(), kVoxelBytes);
  }
  catch (const std::runtime_error & e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(ImageFileCompleteness, NiftiHoldingFewerVoxelsThanAnnouncedIsRefused)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  Write(folder / "whole.nii", Nifti(kVoxelBytes));
  Write(folder / "cut.nii", Nifti(kVoxelBytes - 1));
  EXPECT_EQ(ErrorOf(folder / "whole.nii"), "");
  EXPECT_EQ(ErrorOf(folder / "cut.nii"), (folder / "cut.nii").string() +
                                           ": holds 999 of the 1000 bytes of voxels its header announces "
                                           "(truncated, or written to a full disk)");
  Write(folder / "header.nii", std::vector<char>(100, 0));
  EXPECT_NE(ErrorOf(folder / "header.nii").find("not a NIfTI file"), std::string::npos);
}

TEST(ImageFileCompleteness, GzipNiftiIsCountedDecompressedAndACutStreamRefused)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  WriteGzip(folder / "whole.nii.gz", Nifti(kVoxelBytes));
  WriteGzip(folder / "short.nii.gz", Nifti(kVoxelBytes - 10));
  EXPECT_EQ(ErrorOf(folder / "whole.nii.gz"), "");
  EXPECT_NE(ErrorOf(folder / "short.nii.gz").find("holds 990 of the 1000 bytes"), std::string::npos);
  // The whole stream cut before its end (no trailer): damaged, whatever it held.
  std::ifstream     in(folder / "whole.nii.gz", std::ios::binary);
  std::vector<char> gz((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  gz.resize(gz.size() - 4);
  Write(folder / "cut.nii.gz", gz);
  EXPECT_NE(ErrorOf(folder / "cut.nii.gz").find("has a damaged or cut gzip stream"), std::string::npos);
}

TEST(ImageFileCompleteness, MetaImageRawCompressedAndExternalData)
{
  const fs::path    folder = tfad::test::FreshTestFolder();
  const std::string header = "ObjectType = Image\nNDims = 3\nDimSize = 10 10 5\nElementType = MET_SHORT\n";
  const auto        mha = [&](const std::string & extra, std::size_t bytes) {
    std::string text = header + extra + "ElementDataFile = LOCAL\n" + std::string(bytes, 'x');
    return std::vector<char>(text.begin(), text.end());
  };
  Write(folder / "whole.mha", mha("", kVoxelBytes));
  Write(folder / "cut.mha", mha("", 400));
  EXPECT_EQ(ErrorOf(folder / "whole.mha"), "");
  EXPECT_NE(ErrorOf(folder / "cut.mha").find("holds 400 of the 1000 bytes"), std::string::npos);

  Write(folder / "packed.mha", mha("CompressedData = True\nCompressedDataSize = 300\n", 300));
  Write(folder / "packed-cut.mha", mha("CompressedData = True\nCompressedDataSize = 300\n", 299));
  EXPECT_EQ(ErrorOf(folder / "packed.mha"), "");
  EXPECT_NE(ErrorOf(folder / "packed-cut.mha").find("holds 299 of the 300 bytes of compressed voxels"),
            std::string::npos);

  const std::string mhd = header + "ElementDataFile = data.raw\n";
  Write(folder / "volume.mhd", std::vector<char>(mhd.begin(), mhd.end()));
  Write(folder / "data.raw", std::vector<char>(kVoxelBytes - 1, 0));
  EXPECT_EQ(ErrorOf(folder / "volume.mhd"), (folder / "data.raw").string() +
                                              ": holds 999 of the 1000 bytes of voxels its header announces "
                                              "(truncated, or written to a full disk)");
}

TEST(ImageFileCompleteness, NrrdIsCheckedBeforeItsVolumeIsAllocated)
{
  const fs::path    folder = tfad::test::FreshTestFolder();
  const std::string header = "NRRD0004\n# a comment\ntype: short\ndimension: 3\nsizes: 1024 1024 1024\n";
  const auto        nrrd = [&](const std::string & name, const std::string & fields, const std::string & data) {
    std::ofstream(folder / name, std::ios::binary) << header << fields << "\n" << data;
    return folder / name;
  };
  const auto refused = [&](const fs::path & path, std::uint64_t voxelBytes) {
    try
    {
      tfad::RequireCompleteImageFile(path.string(), voxelBytes);
    }
    catch (const std::runtime_error & e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::uint64_t announced = std::uint64_t(1) << 31; // 1024^3 shorts
  // 1 KB of raw data under a header that announces 2 GiB.
  const fs::path raw = nrrd("raw.nrrd", "encoding: raw\n", std::string(1024, '\0'));
  EXPECT_EQ(refused(raw, announced), raw.string() + ": holds 1024 of the 2147483648 bytes of voxels its header announces "
                                                    "(truncated, or written to a full disk)");
  EXPECT_EQ(refused(raw, 1024), "");
  // A gzip stream of 16 MiB of zeros: counted, not inflated into memory, and short of 2 GiB.
  const fs::path bomb = folder / "bomb.nrrd";
  std::ofstream(bomb, std::ios::binary) << header << "encoding: gzip\n\n";
  {
    gzFile out = gzopen(bomb.string().c_str(), "ab");
    const std::vector<char> zeros(1 << 20, 0);
    for (int k = 0; k < 16; ++k)
    {
      gzwrite(out, zeros.data(), unsigned(zeros.size()));
    }
    gzclose(out);
  }
  EXPECT_EQ(refused(bomb, announced), bomb.string() + ": holds 16777216 of the 2147483648 bytes of voxels its header "
                                                      "announces (truncated, or written to a full disk)");
  EXPECT_EQ(refused(bomb, 1 << 20), ""); // enough for a smaller volume: counting stops there
  // Detached data, and what is not NRRD.
  std::ofstream(folder / "voxels.raw", std::ios::binary) << std::string(100, '\0');
  const fs::path detached = nrrd("detached.nhdr", "encoding: raw\ndata file: voxels.raw\n", "");
  EXPECT_EQ(refused(detached, 200), (folder / "voxels.raw").string() + ": holds 100 of the 200 bytes of voxels its header "
                                                                       "announces (truncated, or written to a full disk)");
  std::ofstream(folder / "fake.nrrd") << "not a nrrd\n";
  EXPECT_EQ(refused(folder / "fake.nrrd", 1), (folder / "fake.nrrd").string() + ": not a NRRD file (no NRRD magic)");
}
