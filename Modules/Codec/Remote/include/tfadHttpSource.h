#ifndef tfadHttpSource_h
#define tfadHttpSource_h

#include "tfadByteSource.h"
#include "tfadCodecError.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace tfad
{
/** Why reading a sidecar over HTTP(S) failed; every RemoteError has one. */
enum class RemoteErrorCode
{
  Connection,   ///< no connection, a timeout, TLS or another transport failure (after its retries)
  HttpStatus,   ///< a final HTTP status (401, 403, 404, ...), or 408, 429, 5xx after every retry
  NoByteRanges, ///< the server ignores Range and answers with the whole file
  BadResponse,  ///< byte ranges other than asked, a missing or invalid Content-Range, no file size
  Truncated,    ///< responses that end early, after every retry
  Changed       ///< the file changed on the server since it was opened (ETag or size)
};

/** \class RemoteError
 * \brief A sidecar that cannot be read over HTTP(S): to the codec a CodecError (Io), with the
 * remote cause in RemoteCode().
 */
class RemoteError : public CodecError
{
public:
  RemoteError(RemoteErrorCode code, const std::string & url, const std::string & section, const std::string & problem)
    : CodecError(CodecErrorCode::Io, url, section, problem)
    , m_RemoteCode(code)
  {}

  RemoteErrorCode RemoteCode() const { return m_RemoteCode; }

private:
  RemoteErrorCode m_RemoteCode;
};

/** How an HttpSource talks to its server. */
struct HttpOptions
{
  unsigned    connections = 4;        ///< transfers in flight at once
  std::size_t rangesPerRequest = 200; ///< byte ranges in one multi-range request
  unsigned    attempts = 4;           ///< tries of a request that fails transiently before giving up
  unsigned    backoffMs = 200;        ///< wait before the second try, doubled before each next one
  long        connectTimeoutMs = 10000;
  long        stallSeconds = 30; ///< a transfer slower than minimumBytesPerSecond this long fails (and is retried)
  long        minimumBytesPerSecond = 1024; ///< below this rate for stallSeconds: a trickle, not a server
  long        requestSeconds = 300;         ///< a request that takes longer fails (and is retried)
  long        fetchSeconds = 900; ///< a read (all its requests, retries included) that takes longer fails
  /** Gaps between wanted ranges fetched rather than split at: below a multipart part's framing
   *  (~100 bytes of boundary and headers), and without multi-range below the cost of a request. */
  std::uint64_t multiRangeGap = 128;
  std::uint64_t singleRangeGap = 16 * 1024;
  std::uint64_t openingBytes = 64 * 1024; ///< fetched at opening: the header and, mostly, the tables
  /** HTTPS: the certificates (a PEM file) a server's must chain to; empty: the system's store
   *  (/etc/ssl/certs, where update-ca-certificates adds a site's own CA). Always verified. */
  std::string certificateAuthorities;
};

/** What an HttpSource has moved, for as long as it is open. */
struct TransferCounts
{
  std::uint64_t requests = 0;     ///< HTTP requests sent, retries included
  std::uint64_t retries = 0;      ///< of those, repeated after a transient failure
  std::uint64_t ranges = 0;       ///< byte ranges received (parts of multi-range answers counted one by one)
  std::uint64_t bytesFetched = 0; ///< file bytes taken into the cache
  std::uint64_t bodyBytes = 0;    ///< response bodies received (multipart framing and aborted bodies included)
};

/** \class HttpSource
 * \brief A sidecar on an HTTP(S) server, read by byte ranges (RFC 9110), for SidecarReader.
 *
 * Opening fetches the file's first bytes (the header and, mostly, its tables) and learns the
 * file's size and ETag. Prefetch fetches the ranges a selection needs: the parts not yet
 * held, adjacent ones and small gaps coalesced, many ranges per
 * request where the server answers multi-range requests (multipart/byteranges), else one
 * range per request; at most `connections` requests in flight. ReadAt serves from the cache
 * and fetches only what it lacks. Every fetched byte stays cached until the source is
 * destroyed, so a new viewpoint, TF or ratio fetches only what it adds.
 *
 * Transient failures (refused or dropped connections, truncated responses, stalls, 408, 429,
 * 5xx) are retried with exponential backoff; 401, 403, 404 fail at once. A hostile or broken
 * server cannot hold a reader: a response is never kept beyond the bytes its ranges ask for
 * (plus multipart framing), a transfer below minimumBytesPerSecond for stallSeconds or longer
 * than requestSeconds fails, and so does a read still unanswered after fetchSeconds. Each request carries
 * If-Match with the ETag seen at opening (If-Unmodified-Since with a weak or no ETag), and
 * each response's size and ETag are checked: a file replaced on the server fails with a clear
 * error instead of mixing two files. A server that ignores Range (answers 200) is refused:
 * reading it would mean downloading the whole file. The CRCs of every part are SidecarReader's,
 * as from a file. Thread-safe; fetches are serialised.
 */
class HttpSource final : public ByteSource
{
public:
  /** Opens `url` (http:// or https://); RemoteError naming the URL if it cannot be read. */
  explicit HttpSource(const std::string & url, const HttpOptions & options = {});
  ~HttpSource() override;
  HttpSource(const HttpSource &) = delete;
  HttpSource & operator=(const HttpSource &) = delete;

  const std::string & Name() const override;
  std::uint64_t       Size() const override;
  Failure             ReadAt(std::uint64_t offset, std::size_t length, std::uint8_t * out) const override;
  Failure             Prefetch(const std::vector<ByteRange> & ranges) const override;

  TransferCounts Counts() const;
  /** Why the last failed ReadAt or Prefetch failed (the reader's CodecError says Io), or none. */
  std::optional<RemoteErrorCode> LastFailure() const;
  /** False once the server answered a multi-range request with the whole file. */
  bool MultiRange() const;
  /** The entity tag the server gave at opening (empty: none). */
  const std::string & ETag() const;

private:
  class Impl;
  std::unique_ptr<Impl> m_Impl;
};

} // namespace tfad

#endif
