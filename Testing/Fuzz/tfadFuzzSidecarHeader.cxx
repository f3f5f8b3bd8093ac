// libFuzzer target: any bytes as a sidecar header whose CRC is made valid, so that every field
// check is reached (mutating a whole file rarely gets past the CRC). Parsing must give a
// header within the format's ranges or throw CodecError.
#include "tfadCodecError.h"
#include "tfadCrc32c.h"
#include "tfadImageGeometry.h"
#include "tfadSidecarFormat.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <vector>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t * data, std::size_t size)
{
  using tfad::sidecar::kHeaderSize;
  std::vector<std::uint8_t> header(kHeaderSize, 0);
  std::memcpy(header.data(), data, std::min(size, kHeaderSize));
  const std::uint32_t crc = tfad::Crc32c(header.data(), kHeaderSize - 4);
  std::memcpy(header.data() + kHeaderSize - 4, &crc, 4);
  // The file size the header's sections add up to is unknown: try the bytes after the header.
  const std::uint64_t fileSize = kHeaderSize + (size > kHeaderSize ? size - kHeaderSize : 0);
  try
  {
    const tfad::sidecar::Header parsed = tfad::sidecar::ParseHeader(header.data(), header.size(), fileSize, "fuzz.tfad");
    if (!tfad::GeometryProblem(parsed.geometry).empty() || !tfad::RescaleProblem(parsed.encoding).empty())
    {
      std::abort(); // accepted a header its own checks refuse
    }
  }
  catch (const tfad::CodecError &)
  {
  }
  return 0;
}
