#include "tfadImageFileCompleteness.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>
#include <vector>

namespace fs = std::filesystem;

namespace tfad
{
namespace
{
bool
EndsWith(const std::string & text, const std::string & suffix)
{
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

[[noreturn]] void
Fail(const std::string & path, const std::string & problem)
{
  throw std::runtime_error(path + ": " + problem);
}

std::string
Incomplete(std::uint64_t held, std::uint64_t needed)
{
  return "holds " + std::to_string(held) + " of the " + std::to_string(needed) +
         " bytes of voxels its header announces (truncated, or written to a full disk)";
}

template <typename T>
T
Load(const std::uint8_t * bytes, bool swap)
{
  std::array<std::uint8_t, sizeof(T)> raw;
  std::memcpy(raw.data(), bytes, sizeof(T));
  if (swap)
  {
    std::reverse(raw.begin(), raw.end());
  }
  T value;
  std::memcpy(&value, raw.data(), sizeof(T));
  return value;
}

/** Where the voxels of a NIfTI-1 or NIfTI-2 file start, from the first 540 bytes. */
std::uint64_t
NiftiVoxelOffset(const std::uint8_t * header, std::size_t size, const std::string & path)
{
  for (const bool swap : { false, true })
  {
    const std::int32_t headerSize = size >= 4 ? Load<std::int32_t>(header, swap) : 0;
    if (headerSize == 348 && size >= 348)
    {
      const float offset = Load<float>(header + 108, swap);
      if (!(offset >= 348 && offset < 1e15f))
      {
        Fail(path, "NIfTI vox_offset " + std::to_string(offset) + " is not a place in the file");
      }
      return std::uint64_t(offset);
    }
    if (headerSize == 540 && size >= 540)
    {
      const std::int64_t offset = Load<std::int64_t>(header + 168, swap);
      if (offset < 540)
      {
        Fail(path, "NIfTI-2 vox_offset " + std::to_string(offset) + " is not a place in the file");
      }
      return std::uint64_t(offset);
    }
  }
  Fail(path, "not a NIfTI file (the header is cut or its size field is neither 348 nor 540)");
}

void
RequireCompleteNifti(const std::string & path, std::uint64_t voxelBytes)
{
  std::ifstream in(path, std::ios::binary);
  std::array<std::uint8_t, 540> header{};
  in.read(reinterpret_cast<char *>(header.data()), header.size());
  const std::uint64_t offset = NiftiVoxelOffset(header.data(), std::size_t(in.gcount()), path);
  const std::uint64_t size = fs::file_size(path);
  if (size < offset + voxelBytes)
  {
    Fail(path, Incomplete(size > offset ? size - offset : 0, voxelBytes));
  }
}

void
RequireCompleteGzipNifti(const std::string & path, std::uint64_t voxelBytes)
{
  gzFile in = gzopen(path.c_str(), "rb");
  if (in == nullptr)
  {
    Fail(path, "cannot open");
  }
  std::vector<std::uint8_t> chunk(1 << 20);
  std::vector<std::uint8_t> header;
  std::uint64_t             total = 0;
  int                       got = 0;
  while ((got = gzread(in, chunk.data(), unsigned(chunk.size()))) > 0)
  {
    if (header.size() < 540)
    {
      header.insert(header.end(), chunk.begin(), chunk.begin() + std::min<std::ptrdiff_t>(got, 540 - header.size()));
    }
    total += std::uint64_t(got);
  }
  // A stream cut before its trailer ends in a short read with Z_BUF_ERROR, not always -1.
  int               code = Z_OK;
  std::string       error = gzerror(in, &code);
  if (error.rfind(path + ": ", 0) == 0) // zlib puts the path in front
  {
    error.erase(0, path.size() + 2);
  }
  gzclose(in);
  if (got < 0 || code != Z_OK)
  {
    Fail(path, "has a damaged or cut gzip stream (" + error + ")");
  }
  const std::uint64_t offset = NiftiVoxelOffset(header.data(), header.size(), path);
  if (total < offset + voxelBytes)
  {
    Fail(path, Incomplete(total > offset ? total - offset : 0, voxelBytes));
  }
}

/** Bytes a zlib stream (gzip with `gzip`) inflates to, counted up to `enough` (then the voxels
 *  are all there, however much more a bomb would give); refuses a stream that is damaged or
 *  ends early. */
std::uint64_t
InflatedSize(std::ifstream & in, const std::string & path, bool gzip = false,
             std::uint64_t enough = std::numeric_limits<std::uint64_t>::max())
{
  z_stream stream{};
  if (inflateInit2(&stream, gzip ? 16 + MAX_WBITS : MAX_WBITS) != Z_OK)
  {
    Fail(path, "cannot start zlib");
  }
  std::vector<unsigned char> input(1 << 20), output(1 << 20);
  std::uint64_t              total = 0;
  int                        status = Z_OK;
  while (status != Z_STREAM_END)
  {
    if (stream.avail_in == 0)
    {
      in.read(reinterpret_cast<char *>(input.data()), std::streamsize(input.size()));
      stream.next_in = input.data();
      stream.avail_in = unsigned(in.gcount());
      if (stream.avail_in == 0)
      {
        break;
      }
    }
    stream.next_out = output.data();
    stream.avail_out = unsigned(output.size());
    status = inflate(&stream, Z_NO_FLUSH);
    total += output.size() - stream.avail_out;
    if (status != Z_OK && status != Z_STREAM_END)
    {
      break;
    }
    if (total >= enough)
    {
      inflateEnd(&stream);
      return total;
    }
  }
  inflateEnd(&stream);
  if (status != Z_STREAM_END)
  {
    Fail(path, "has damaged or cut compressed voxels");
  }
  return total;
}

void
RequireCompleteMetaImage(const std::string & path, std::uint64_t voxelBytes)
{
  std::ifstream                      in(path, std::ios::binary);
  std::map<std::string, std::string> fields;
  std::string                        line;
  while (std::getline(in, line))
  {
    const auto equals = line.find('=');
    if (equals == std::string::npos)
    {
      continue;
    }
    const auto trim = [](std::string text) {
      const auto first = text.find_first_not_of(" \t\r"), last = text.find_last_not_of(" \t\r");
      return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
    };
    const std::string key = trim(line.substr(0, equals));
    fields[key] = trim(line.substr(equals + 1));
    if (key == "ElementDataFile")
    {
      break;
    }
  }
  const std::string dataFile = fields["ElementDataFile"];
  const bool        compressed = fields["CompressedData"] == "True" || fields["CompressedData"] == "true";
  if (dataFile.empty())
  {
    Fail(path, "MetaImage header without ElementDataFile");
  }
  std::uint64_t available = 0;
  std::string   where = path;
  if (dataFile == "LOCAL" || dataFile == "Local" || dataFile == "local")
  {
    const std::uint64_t start = std::uint64_t(std::streamoff(in.tellg()));
    available = fs::file_size(path) - std::min<std::uint64_t>(start, fs::file_size(path));
  }
  else if (dataFile.find('%') != std::string::npos || dataFile.rfind("LIST", 0) == 0)
  {
    return; // slices in files of their own: MetaIO checks each as it opens it
  }
  else
  {
    where = (fs::path(path).parent_path() / dataFile).string();
    std::error_code error;
    available = fs::file_size(where, error);
    if (error)
    {
      Fail(where, "the voxel file the header names cannot be read (" + error.message() + ")");
    }
    if (const auto skip = fields.find("HeaderSize"); skip != fields.end() && std::stoll(skip->second) > 0)
    {
      available -= std::min<std::uint64_t>(available, std::uint64_t(std::stoll(skip->second)));
    }
    in = std::ifstream(where, std::ios::binary);
    in.seekg(std::streamoff(fs::file_size(where) - available));
  }
  if (!compressed)
  {
    if (available < voxelBytes)
    {
      Fail(where, Incomplete(available, voxelBytes));
    }
    return;
  }
  if (const auto size = fields.find("CompressedDataSize"); size != fields.end())
  {
    const std::uint64_t stored = std::stoull(size->second);
    if (available < stored)
    {
      Fail(where, "holds " + std::to_string(available) + " of the " + std::to_string(stored) +
                    " bytes of compressed voxels its header announces (truncated, or written to a full disk)");
    }
    return;
  }
  const std::uint64_t inflated = InflatedSize(in, where);
  if (inflated < voxelBytes)
  {
    Fail(where, Incomplete(inflated, voxelBytes));
  }
}
/** A NRRD file's fields ("key: value") up to the blank line that ends its header; `end` is
 *  where the attached data starts. At most 1 MiB of header. */
std::map<std::string, std::string>
NrrdFields(const std::string & path, std::uint64_t & end)
{
  std::ifstream                      in(path, std::ios::binary);
  std::map<std::string, std::string> fields;
  std::string                        line;
  if (!std::getline(in, line) || line.rfind("NRRD", 0) != 0)
  {
    Fail(path, "not a NRRD file (no NRRD magic)");
  }
  while (std::getline(in, line) && !(line.empty() || line == "\r"))
  {
    if (in.tellg() > std::streamoff(1 << 20))
    {
      Fail(path, "a NRRD header longer than 1 MiB");
    }
    const auto colon = line.find(": ");
    if (line[0] != '#' && colon != std::string::npos && line.find(":=") == std::string::npos)
    {
      std::string key = line.substr(0, colon);
      key.erase(std::remove(key.begin(), key.end(), ' '), key.end()); // "data file" and "datafile"
      const auto last = line.find_last_not_of(" \t\r");
      fields[key] = line.substr(colon + 2, last == std::string::npos ? 0 : last + 1 - colon - 2);
    }
  }
  end = in ? std::uint64_t(std::streamoff(in.tellg())) : fs::file_size(path);
  return fields;
}

void
RequireCompleteNrrd(const std::string & path, std::uint64_t voxelBytes)
{
  std::uint64_t                            start = 0;
  const std::map<std::string, std::string> fields = NrrdFields(path, start);
  std::string                              where = path;
  if (const auto data = fields.find("datafile"); data != fields.end())
  {
    if (data->second.find('%') != std::string::npos || data->second.rfind("LIST", 0) == 0)
    {
      return; // slices in files of their own
    }
    where = (fs::path(path).parent_path() / data->second).string();
    start = 0;
  }
  std::error_code     error;
  const std::uint64_t size = fs::file_size(where, error);
  if (error)
  {
    Fail(where, "the voxel file the header names cannot be read (" + error.message() + ")");
  }
  if (const auto skip = fields.find("byteskip"); skip != fields.end() && std::stoll(skip->second) > 0)
  {
    start += std::uint64_t(std::stoll(skip->second));
  }
  const std::uint64_t available = size - std::min(size, start);
  const std::string   encoding = fields.count("encoding") ? fields.at("encoding") : "raw";
  if (encoding == "gzip" || encoding == "gz")
  {
    std::ifstream in(where, std::ios::binary);
    in.seekg(std::streamoff(start));
    if (const std::uint64_t inflated = InflatedSize(in, where, true, voxelBytes); inflated < voxelBytes)
    {
      Fail(where, Incomplete(inflated, voxelBytes));
    }
    return;
  }
  // Raw holds the bytes; text at least a character per value, hex two per byte.
  const std::uint64_t least = encoding == "raw"                                                ? voxelBytes
                              : encoding == "hex"                                              ? 2 * voxelBytes
                              : encoding == "ascii" || encoding == "text" || encoding == "txt" ? voxelBytes / 8
                                                                                               : 0;
  if (available < least)
  {
    Fail(where, Incomplete(available, least));
  }
}
} // namespace

void
RequireCompleteImageFile(const std::string & path, std::uint64_t voxelBytes)
{
  try
  {
    if (EndsWith(path, ".nii"))
    {
      RequireCompleteNifti(path, voxelBytes);
    }
    else if (EndsWith(path, ".nii.gz"))
    {
      RequireCompleteGzipNifti(path, voxelBytes);
    }
    else if (EndsWith(path, ".mha") || EndsWith(path, ".mhd"))
    {
      RequireCompleteMetaImage(path, voxelBytes);
    }
    else if (EndsWith(path, ".nrrd") || EndsWith(path, ".nhdr"))
    {
      RequireCompleteNrrd(path, voxelBytes);
    }
  }
  catch (const fs::filesystem_error & e)
  {
    Fail(path, e.code().message());
  }
  catch (const std::logic_error &) // std::stoll on a header field that is not a number
  {
    Fail(path, "a header field is not a number");
  }
}

} // namespace tfad
