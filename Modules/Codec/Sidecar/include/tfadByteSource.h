#ifndef tfadByteSource_h
#define tfadByteSource_h

#include "tfadCodecError.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tfad
{
/** A span of bytes of a source. */
struct ByteRange
{
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
};

/** \brief Random-access bytes a sidecar is read from: a file, memory, a server (Codec/Remote).
 *
 * ReadAt is called from several threads at once and must be safe for that. Failures are
 * returned, not thrown, so that the reader can name the section it was reading.
 */
class ByteSource
{
public:
  /** What went wrong with a read; empty text: nothing. */
  struct Failure
  {
    CodecErrorCode code = CodecErrorCode::Io;
    std::string    text;
  };

  virtual ~ByteSource() = default;
  /** The name errors give: the file's path, or what the caller chose. */
  virtual const std::string & Name() const = 0;
  virtual std::uint64_t       Size() const = 0;
  /** Exactly `length` bytes at `offset` into `out`; past the end is a Truncated failure. */
  virtual Failure ReadAt(std::uint64_t offset, std::size_t length, std::uint8_t * out) const = 0;
  /** The ranges (ascending, not overlapping) the reader is about to read: a remote source
   *  fetches them in a few requests instead of one per ReadAt. Local sources need nothing. */
  virtual Failure Prefetch(const std::vector<ByteRange> & ranges) const
  {
    static_cast<void>(ranges);
    return {};
  }
  /** Gaps between wanted ranges that a reader had better read through than split a read at:
   *  what a read call costs, in bytes copied (a local file's system call); 0 where every byte
   *  read is a byte fetched. */
  virtual std::uint64_t ReadThroughGap() const { return 0; }
};

/** A regular file, read with pread; throws CodecError (Io) if it cannot be opened. */
std::unique_ptr<ByteSource> OpenFileSource(const std::string & path);
/** Bytes in memory, named `name` in errors. */
std::unique_ptr<ByteSource> MakeMemorySource(std::vector<std::uint8_t> bytes, std::string name);

} // namespace tfad

#endif
