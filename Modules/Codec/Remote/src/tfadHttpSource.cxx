#include "tfadHttpSource.h"
#include "tfadSidecarLocation.h"

#include "tfadHttpRanges.h"
#include "tfadRangeCache.h"

#include <curl/curl.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <mutex>
#include <optional>
#include <stdexcept>

namespace tfad
{
namespace
{
using Clock = std::chrono::steady_clock;

/** A failure that ends a fetch. */
struct RemoteFailure : std::runtime_error
{
  RemoteFailure(RemoteErrorCode why, const std::string & message)
    : std::runtime_error(message)
    , code(why)
  {}
  RemoteErrorCode code;
};

std::string
Trimmed(const std::string & text)
{
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  const std::size_t last = text.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}

std::string
BytesText(const std::vector<ByteRange> & ranges)
{
  const ByteRange & first = ranges.front();
  const ByteRange & last = ranges.back();
  return "bytes " + std::to_string(first.offset) + "-" + std::to_string(last.offset + last.length - 1) +
         (ranges.size() > 1 ? " (" + std::to_string(ranges.size()) + " ranges)" : "");
}

/** One byte-range request, and how often it was tried. */
struct Request
{
  std::vector<ByteRange> ranges;
  unsigned               attempt = 0;
  Clock::time_point      notBefore{};
};

/** The easy handle and the response of one try of a request. */
class Transfer
{
public:
  Transfer(CURLM * multi, Request asked)
    : m_Multi(multi)
    , request(std::move(asked))
    , easy(curl_easy_init())
  {
    if (!easy)
    {
      throw RemoteFailure(RemoteErrorCode::Connection, "libcurl cannot make a transfer (out of memory?)");
    }
    error[0] = '\0';
  }
  ~Transfer()
  {
    if (added)
    {
      curl_multi_remove_handle(m_Multi, easy);
    }
    curl_easy_cleanup(easy);
    curl_slist_free_all(headers);
  }
  Transfer(const Transfer &) = delete;
  Transfer & operator=(const Transfer &) = delete;

  static std::size_t OnHeader(char * data, std::size_t size, std::size_t count, void * user)
  {
    auto &            t = *static_cast<Transfer *>(user);
    const std::string line(data, size * count);
    if (line.compare(0, 5, "HTTP/") == 0)
    {
      // A new response (after a redirect or a 100 Continue): forget the last one's headers.
      const std::size_t space = line.find(' ');
      t.status = space == std::string::npos ? 0 : std::strtol(line.c_str() + space + 1, nullptr, 10);
      t.contentType.clear();
      t.contentRange.clear();
      t.etag.clear();
      t.lastModified.clear();
      return size * count;
    }
    const std::size_t colon = line.find(':');
    if (colon != std::string::npos)
    {
      const std::string name = AsciiLower(line.substr(0, colon));
      const std::string value = Trimmed(line.substr(colon + 1));
      if (name == "content-type")
        t.contentType = value;
      else if (name == "content-range")
        t.contentRange = value;
      else if (name == "etag")
        t.etag = value;
      else if (name == "last-modified")
        t.lastModified = value;
    }
    return size * count;
  }
  static std::size_t OnBody(char * data, std::size_t size, std::size_t count, void * user)
  {
    auto & t = *static_cast<Transfer *>(user);
    t.received += size * count;
    if (t.status == 200)
    {
      t.wholeFile = true; // Range ignored: stop instead of downloading everything
      return 0;
    }
    if (t.status == 206)
    {
      if (t.body.size() + size * count > t.mostBody)
      {
        t.overlong = true; // an endless or inflated answer: stop before holding it
        return 0;
      }
      t.body.insert(t.body.end(), data, data + size * count);
    }
    return size * count;
  }

  CURLM *                   m_Multi;
  Request                   request;
  CURL *                    easy;
  curl_slist *              headers = nullptr;
  bool                      added = false;
  long                      status = 0;
  std::string               contentType, contentRange, etag, lastModified;
  std::vector<std::uint8_t> body;
  std::uint64_t             received = 0;
  std::uint64_t             mostBody = 0; ///< the bytes asked for and the framing of their parts
  bool                      wholeFile = false;
  bool                      overlong = false; ///< the body grew past mostBody
  char                      error[CURL_ERROR_SIZE];
};

/** A multi handle, libcurl initialised first (once per process). */
CURLM *
NewMulti()
{
  static std::once_flag global;
  std::call_once(global, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
  return curl_multi_init();
}

bool
Transient(CURLcode code)
{
  switch (code)
  {
    case CURLE_COULDNT_CONNECT:
    case CURLE_OPERATION_TIMEDOUT:
    case CURLE_PARTIAL_FILE:
    case CURLE_RECV_ERROR:
    case CURLE_SEND_ERROR:
    case CURLE_GOT_NOTHING:
    case CURLE_HTTP2:
    case CURLE_HTTP2_STREAM:
      return true;
    default:
      return false;
  }
}

std::string
CurlText(CURLcode code, const char * detail)
{
  if (code == CURLE_PARTIAL_FILE)
  {
    return "the response ended early (truncated)";
  }
  std::string text = curl_easy_strerror(code);
  if (code == CURLE_PEER_FAILED_VERIFICATION)
  {
    text = "the server's certificate is not trusted (the system's certificate store, or HttpOptions::certificateAuthorities)";
  }
  if (detail[0] != '\0' && text != detail)
  {
    text += " (" + Trimmed(detail) + ")";
  }
  return text;
}
} // namespace

class HttpSource::Impl
{
public:
  Impl(const std::string & url, const HttpOptions & options)
    : m_Url(url)
    , m_Name(RedactedLocation(url))
    , m_Options(options)
  {
    m_Options.connections = std::max(1u, m_Options.connections);
    m_Options.attempts = std::max(1u, m_Options.attempts);
    m_Options.rangesPerRequest = std::max<std::size_t>(1, m_Options.rangesPerRequest);
    if (!m_Multi)
    {
      throw RemoteFailure(RemoteErrorCode::Connection, "libcurl cannot start (out of memory?)");
    }
    curl_multi_setopt(m_Multi.get(), CURLMOPT_MAX_HOST_CONNECTIONS, long(m_Options.connections));
    Fetch({ Request{ { { 0, std::max<std::uint64_t>(1, m_Options.openingBytes) } } } }, true);
  }
  Impl(const Impl &) = delete;
  Impl & operator=(const Impl &) = delete;

  /** Fetches what `ranges` needs beyond the cache; throws RemoteFailure. */
  void FetchMissing(const std::vector<ByteRange> & ranges)
  {
    std::lock_guard<std::mutex> fetching(m_FetchMutex);
    std::vector<ByteRange>      missing;
    {
      std::lock_guard<std::mutex> lock(m_Mutex);
      std::vector<ByteRange>      inside;
      for (const ByteRange & r : ranges)
      {
        if (r.length > 0 && r.offset < m_Size)
        {
          inside.push_back({ r.offset, std::min(r.length, m_Size - r.offset) });
        }
      }
      missing = m_Cache.Missing(inside, m_MultiRange ? m_Options.multiRangeGap : m_Options.singleRangeGap);
    }
    if (!missing.empty())
    {
      Fetch(Requests(missing), false);
    }
  }

  bool Copy(std::uint64_t offset, std::uint64_t length, std::uint8_t * out) const
  {
    std::lock_guard<std::mutex> lock(m_Mutex);
    return m_Cache.Copy(offset, length, out);
  }

  const std::string m_Url;
  const std::string m_Name; ///< the URL as messages show it, without its credentials
  HttpOptions       m_Options;
  std::uint64_t     m_Size = 0;
  std::string       m_ETag, m_LastModified;
  bool              m_MultiRange = true;
  mutable std::mutex m_Mutex; ///< guards the cache, the counts and the last failure
  RangeCache         m_Cache;
  TransferCounts     m_Counts;
  std::optional<RemoteErrorCode> m_LastFailure; ///< of the last failed fetch

private:
  /** Requests for `missing`: long ranges cut so the connections share the work (and a retry
   *  repeats little), then as many ranges per request as the server takes. */
  std::vector<Request> Requests(const std::vector<ByteRange> & missing) const
  {
    std::uint64_t total = 0;
    for (const ByteRange & r : missing)
    {
      total += r.length;
    }
    const std::uint64_t chunk =
      std::clamp<std::uint64_t>(total / (2 * m_Options.connections), 64 * 1024, 16 * 1024 * 1024);
    const std::size_t    perRequest = m_MultiRange ? m_Options.rangesPerRequest : 1;
    std::vector<Request> requests;
    std::uint64_t        bytes = 0;
    for (const ByteRange & r : missing)
    {
      for (std::uint64_t at = r.offset; at < r.offset + r.length;)
      {
        const ByteRange piece{ at, std::min(chunk, r.offset + r.length - at) };
        if (requests.empty() || requests.back().ranges.size() >= perRequest || bytes + piece.length > chunk)
        {
          requests.emplace_back();
          bytes = 0;
        }
        requests.back().ranges.push_back(piece);
        bytes += piece.length;
        at += piece.length;
      }
    }
    return requests;
  }

  std::unique_ptr<Transfer> Start(Request request, bool opening)
  {
    auto  t = std::make_unique<Transfer>(m_Multi.get(), std::move(request));
    CURL * e = t->easy;
    // A multipart part's framing (boundary, type, range) is about a hundred bytes.
    t->mostBody = 1024;
    for (const ByteRange & r : t->request.ranges)
    {
      t->mostBody += r.length + 512;
    }
    const std::string ranges = RangeList(t->request.ranges);
    curl_easy_setopt(e, CURLOPT_URL, m_Url.c_str());
    curl_easy_setopt(e, CURLOPT_RANGE, ranges.c_str()); // copied by libcurl
    curl_easy_setopt(e, CURLOPT_HEADERFUNCTION, &Transfer::OnHeader);
    curl_easy_setopt(e, CURLOPT_HEADERDATA, t.get());
    curl_easy_setopt(e, CURLOPT_WRITEFUNCTION, &Transfer::OnBody);
    curl_easy_setopt(e, CURLOPT_WRITEDATA, t.get());
    curl_easy_setopt(e, CURLOPT_ERRORBUFFER, t->error);
    curl_easy_setopt(e, CURLOPT_PRIVATE, t.get());
    curl_easy_setopt(e, CURLOPT_NOSIGNAL, 1L);
    curl_easy_setopt(e, CURLOPT_FOLLOWLOCATION, 1L);
    curl_easy_setopt(e, CURLOPT_MAXREDIRS, 5L);
    curl_easy_setopt(e, CURLOPT_CONNECTTIMEOUT_MS, m_Options.connectTimeoutMs);
    curl_easy_setopt(e, CURLOPT_LOW_SPEED_LIMIT, std::max(1L, m_Options.minimumBytesPerSecond));
    curl_easy_setopt(e, CURLOPT_LOW_SPEED_TIME, std::max(1L, m_Options.stallSeconds));
    curl_easy_setopt(e, CURLOPT_TIMEOUT_MS, std::max(1L, m_Options.requestSeconds) * 1000L);
    curl_easy_setopt(e, CURLOPT_USERAGENT, "tfad");
    if (!m_Options.certificateAuthorities.empty())
    {
      curl_easy_setopt(e, CURLOPT_CAINFO, m_Options.certificateAuthorities.c_str());
    }
    if (!opening)
    {
      // The file as opened, or a clear failure (412) instead of parts of another file.
      const bool strong = !m_ETag.empty() && m_ETag.compare(0, 2, "W/") != 0;
      if (strong || !m_LastModified.empty())
      {
        const std::string condition = strong ? "If-Match: " + m_ETag : "If-Unmodified-Since: " + m_LastModified;
        t->headers = curl_slist_append(nullptr, condition.c_str());
        curl_easy_setopt(e, CURLOPT_HTTPHEADER, t->headers);
      }
    }
    if (curl_multi_add_handle(m_Multi.get(), e) != CURLM_OK)
    {
      throw RemoteFailure(RemoteErrorCode::Connection, "libcurl cannot start a transfer");
    }
    t->added = true;
    std::lock_guard<std::mutex> lock(m_Mutex);
    ++m_Counts.requests;
    m_Counts.retries += t->request.attempt > 0 ? 1 : 0;
    return t;
  }

  /** Runs the requests, at most `connections` at once, retrying transient failures. */
  void Fetch(std::vector<Request> requests, bool opening)
  {
    std::deque<Request>                    waiting(std::make_move_iterator(requests.begin()),
                                                   std::make_move_iterator(requests.end()));
    std::vector<std::unique_ptr<Transfer>> running;
    const auto                             deadline = Clock::now() + std::chrono::seconds(std::max(1L, m_Options.fetchSeconds));
    while (!waiting.empty() || !running.empty())
    {
      const auto now = Clock::now();
      if (now > deadline)
      {
        throw RemoteFailure(RemoteErrorCode::Connection, BytesText((waiting.empty() ? running.front()->request : waiting.front()).ranges) +
                                                           ": no answer within " + std::to_string(m_Options.fetchSeconds) +
                                                           " s (HttpOptions::fetchSeconds), retries included");
      }
      for (auto r = waiting.begin(); r != waiting.end() && running.size() < m_Options.connections;)
      {
        if (r->notBefore <= now)
        {
          running.push_back(Start(std::move(*r), opening));
          r = waiting.erase(r);
        }
        else
        {
          ++r;
        }
      }
      int active = 0;
      curl_multi_perform(m_Multi.get(), &active);
      int       left = 0;
      CURLMsg * message = nullptr;
      while ((message = curl_multi_info_read(m_Multi.get(), &left)) != nullptr)
      {
        if (message->msg != CURLMSG_DONE)
        {
          continue;
        }
        const CURLcode code = message->data.result;
        const auto     done = std::find_if(running.begin(), running.end(),
                                           [&](const auto & t) { return t->easy == message->easy_handle; });
        std::unique_ptr<Transfer> t = std::move(*done);
        running.erase(done);
        Finish(*t, code, opening, waiting);
      }
      if (!waiting.empty() || !running.empty())
      {
        int timeout = 100;
        if (running.empty() && !waiting.empty())
        {
          const auto next = std::min_element(waiting.begin(), waiting.end(), [](const Request & a, const Request & b) {
                              return a.notBefore < b.notBefore;
                            })->notBefore;
          timeout = int(std::clamp<long long>(
            std::chrono::duration_cast<std::chrono::milliseconds>(next - Clock::now()).count(), 0, 100));
        }
        curl_multi_poll(m_Multi.get(), nullptr, 0, timeout, nullptr);
      }
    }
  }

  /** A body past what was asked (throws), or the whole file for a Range request: asked again
   *  one range per request when it asked for many, else refused (throws). */
  void RefuseUnboundedAnswer(const Transfer & t, const std::string & what, std::deque<Request> & waiting)
  {
    if (t.overlong)
    {
      throw RemoteFailure(RemoteErrorCode::BadResponse, what + ": the server sent more than the " + std::to_string(t.mostBody) +
                                                          " bytes these ranges and their framing take");
    }
    if (t.request.ranges.size() > 1)
    {
      OneRangePerRequest(t.request.ranges, waiting);
      return;
    }
    throw RemoteFailure(RemoteErrorCode::NoByteRanges,
                        "the server ignores byte ranges (HTTP 200 to a Range request); download the file and open the copy");
  }

  /** Takes a finished try into the cache, or queues its retry, or throws. */
  void Finish(Transfer & t, CURLcode code, bool opening, std::deque<Request> & waiting)
  {
    {
      std::lock_guard<std::mutex> lock(m_Mutex);
      m_Counts.bodyBytes += t.received;
    }
    const std::string what = BytesText(t.request.ranges);
    if (t.overlong || t.wholeFile)
    {
      RefuseUnboundedAnswer(t, what, waiting);
      return;
    }
    std::string     problem;
    RemoteErrorCode problemCode{};
    if (code != CURLE_OK)
    {
      if (!Transient(code))
      {
        throw RemoteFailure(RemoteErrorCode::Connection, what + ": " + CurlText(code, t.error));
      }
      problem = CurlText(code, t.error);
      problemCode = code == CURLE_PARTIAL_FILE ? RemoteErrorCode::Truncated : RemoteErrorCode::Connection;
    }
    else if (t.status == 206)
    {
      try
      {
        const std::vector<ByteRange> unanswered = Take(t, opening);
        if (unanswered.empty())
        {
          return;
        }
        if (t.request.ranges.size() == 1 || !MultipartBoundary(t.contentType).empty())
        {
          throw RemoteFailure(RemoteErrorCode::BadResponse, "the server answered other byte ranges than asked (" + what + ")");
        }
        OneRangePerRequest(unanswered, waiting); // one part for many ranges
        return;
      }
      catch (const std::invalid_argument & truncated)
      {
        problem = truncated.what(); // a short body: try again
        problemCode = RemoteErrorCode::Truncated;
      }
    }
    else if (t.status == 416 && opening)
    {
      const auto range = ParseContentRange(t.contentRange);
      if (!range || !range->total)
      {
        throw RemoteFailure(RemoteErrorCode::BadResponse, "the server answered HTTP 416 without the file's size");
      }
      Opened(t, *range->total); // an empty file: the reader says what is wrong with it
      return;
    }
    else if (t.status == 408 || t.status == 429 || t.status >= 500)
    {
      problem = "HTTP " + std::to_string(t.status);
      problemCode = RemoteErrorCode::HttpStatus;
    }
    else
    {
      const RemoteErrorCode why = t.status == 412 ? RemoteErrorCode::Changed : RemoteErrorCode::HttpStatus; // If-Match failed
      throw RemoteFailure(why, what + ": " + StatusText(t.status));
    }
    if (t.request.attempt + 1 >= m_Options.attempts)
    {
      throw RemoteFailure(problemCode, what + ": " + problem + " (after " + std::to_string(m_Options.attempts) + " attempts)");
    }
    Request again = std::move(t.request);
    const unsigned wait = m_Options.backoffMs << std::min(again.attempt, 16u);
    ++again.attempt;
    again.notBefore = Clock::now() + std::chrono::milliseconds(wait);
    waiting.push_back(std::move(again));
  }

  /** The server takes one range at a time (S3 among them: it answers a multi-range request
   *  with the whole file or one range): from now on ask range by range, for `ranges` and for
   *  the requests still waiting (those running come back through Finish). */
  void OneRangePerRequest(const std::vector<ByteRange> & ranges, std::deque<Request> & waiting)
  {
    {
      std::lock_guard<std::mutex> lock(m_Mutex);
      m_MultiRange = false;
    }
    std::deque<Request> single;
    for (const ByteRange & range : ranges)
    {
      single.push_back(Request{ { range } });
    }
    for (const Request & r : waiting)
    {
      for (const ByteRange & range : r.ranges)
      {
        single.push_back(Request{ { range }, r.attempt, r.notBefore });
      }
    }
    waiting = std::move(single);
  }

  static std::string StatusText(long status)
  {
    switch (status)
    {
      case 401:
        return "access denied (HTTP 401: credentials needed)";
      case 403:
        return "access denied (HTTP 403)";
      case 404:
        return "not found (HTTP 404)";
      case 410:
        return "gone (HTTP 410)";
      case 412:
        return "changed on the server since it was opened (HTTP 412: its ETag no longer matches)";
      case 416:
        return "changed on the server since it was opened (HTTP 416: it no longer holds the bytes asked)";
      default:
        return "HTTP " + std::to_string(status);
    }
  }

  void Opened(const Transfer & t, std::uint64_t size)
  {
    m_Size = size;
    m_ETag = t.etag;
    m_LastModified = t.lastModified;
  }

  /** Checks a 206 response against the file as opened and caches its parts; returns what of the
   *  request it did not answer. A body shorter than its ranges throws std::invalid_argument
   *  (retried); the rest RemoteFailure. */
  std::vector<ByteRange> Take(const Transfer & t, bool opening)
  {
    std::vector<BodyPart>       parts;
    std::optional<std::uint64_t> total;
    if (const std::string boundary = MultipartBoundary(t.contentType); !boundary.empty())
    {
      try
      {
        parts = ParseMultipartByteRanges(boundary, t.body);
      }
      catch (const std::runtime_error & e)
      {
        throw std::invalid_argument(e.what());
      }
    }
    else
    {
      const auto range = ParseContentRange(t.contentRange);
      if (!range || !range->served)
      {
        throw RemoteFailure(RemoteErrorCode::BadResponse, "HTTP 206 without a valid Content-Range (\"" + t.contentRange + "\")");
      }
      if (t.body.size() != range->last - range->first + 1)
      {
        throw std::invalid_argument("the response ended early (truncated)");
      }
      total = range->total;
      parts.push_back({ range->first, t.body.data(), t.body.size() });
    }
    if (opening)
    {
      if (!total)
      {
        throw RemoteFailure(RemoteErrorCode::BadResponse, "the server did not give the file's size (Content-Range)");
      }
      Opened(t, *total);
    }
    else if (!m_ETag.empty() && !t.etag.empty() && t.etag != m_ETag)
    {
      throw RemoteFailure(RemoteErrorCode::Changed, "changed on the server since it was opened (ETag " + m_ETag + ", now " + t.etag + ")");
    }
    else if (total && *total != m_Size)
    {
      throw RemoteFailure(RemoteErrorCode::Changed, "changed on the server since it was opened (" + std::to_string(m_Size) + " bytes, now " +
                          std::to_string(*total) + ")");
    }
    std::lock_guard<std::mutex> lock(m_Mutex);
    m_Counts.ranges += parts.size();
    for (const BodyPart & part : parts)
    {
      const std::uint64_t before = m_Cache.Bytes();
      m_Cache.Insert(part.offset, part.data, part.length);
      m_Counts.bytesFetched += m_Cache.Bytes() - before;
    }
    std::vector<ByteRange> asked;
    for (const ByteRange & r : t.request.ranges)
    {
      if (r.offset < m_Size)
      {
        asked.push_back({ r.offset, std::min(r.length, m_Size - r.offset) });
      }
    }
    return m_Cache.Missing(asked);
  }

  /** Cleaned up however the constructor ends (a failed opening throws from it). */
  std::unique_ptr<CURLM, decltype(&curl_multi_cleanup)> m_Multi{ NewMulti(), &curl_multi_cleanup };
  std::mutex m_FetchMutex; ///< one fetch at a time: the multi handle is not thread-safe
};

HttpSource::HttpSource(const std::string & url, const HttpOptions & options)
{
  try
  {
    m_Impl = std::make_unique<Impl>(url, options);
  }
  catch (const RemoteFailure & e)
  {
    throw RemoteError(e.code, RedactedLocation(url), "header", e.what());
  }
}

HttpSource::~HttpSource() = default;

const std::string &
HttpSource::Name() const
{
  return m_Impl->m_Name;
}

std::uint64_t
HttpSource::Size() const
{
  return m_Impl->m_Size;
}

ByteSource::Failure
HttpSource::ReadAt(std::uint64_t offset, std::size_t length, std::uint8_t * out) const
{
  if (offset > m_Impl->m_Size || length > m_Impl->m_Size - offset)
  {
    return { CodecErrorCode::Truncated, "the file ends early (truncated)" };
  }
  if (m_Impl->Copy(offset, length, out))
  {
    return {};
  }
  if (Failure failure = Prefetch({ { offset, length } }); !failure.text.empty())
  {
    return failure;
  }
  if (!m_Impl->Copy(offset, length, out))
  {
    std::lock_guard<std::mutex> lock(m_Impl->m_Mutex);
    m_Impl->m_LastFailure = RemoteErrorCode::BadResponse;
    return { CodecErrorCode::Io, "the server did not give bytes " + std::to_string(offset) + "+" + std::to_string(length) };
  }
  return {};
}

ByteSource::Failure
HttpSource::Prefetch(const std::vector<ByteRange> & ranges) const
{
  try
  {
    m_Impl->FetchMissing(ranges);
    return {};
  }
  catch (const RemoteFailure & e)
  {
    std::lock_guard<std::mutex> lock(m_Impl->m_Mutex);
    m_Impl->m_LastFailure = e.code;
    return { CodecErrorCode::Io, e.what() };
  }
  catch (const std::bad_alloc &)
  {
    return { CodecErrorCode::Io, "out of memory while fetching" };
  }
}

TransferCounts
HttpSource::Counts() const
{
  std::lock_guard<std::mutex> lock(m_Impl->m_Mutex);
  return m_Impl->m_Counts;
}

std::optional<RemoteErrorCode>
HttpSource::LastFailure() const
{
  std::lock_guard<std::mutex> lock(m_Impl->m_Mutex);
  return m_Impl->m_LastFailure;
}

bool
HttpSource::MultiRange() const
{
  std::lock_guard<std::mutex> lock(m_Impl->m_Mutex);
  return m_Impl->m_MultiRange;
}

const std::string &
HttpSource::ETag() const
{
  return m_Impl->m_ETag;
}

} // namespace tfad
