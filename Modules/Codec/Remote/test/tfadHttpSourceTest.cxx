#include "tfadHttpSource.h"
#include "tfadLodSelector.h"
#include "tfadNginxServer.h"
#include "tfadSelectionDecoding.h"
#include "tfadSidecarLocation.h"
#include "tfadSidecarWriter.h"
#include "tfadTestFolder.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <future>
#include <poll.h>

namespace
{
using tfad::Level;
namespace fs = std::filesystem;

/** A 96 x 80 x 48 volume (stored = HU + 1024): a dense core in noisy soft tissue, air around. */
std::vector<std::int16_t>
Voxels()
{
  std::vector<std::int16_t> voxels;
  std::uint32_t             hash = 11;
  for (std::size_t z = 0; z < 48; ++z)
    for (std::size_t y = 0; y < 80; ++y)
      for (std::size_t x = 0; x < 96; ++x)
      {
        hash = hash * 1664525u + 1013904223u;
        const double r = std::hypot(double(x) - 48, double(y) - 40);
        const double hu = r < 12 ? 400 + 3 * double(z) : r < 34 ? 40 + double(hash >> 26) : -1000;
        voxels.push_back(static_cast<std::int16_t>(hu + 1024));
      }
  return voxels;
}

void
WriteSidecar(const fs::path & path)
{
  tfad::VolumeDescription volume;
  volume.geometry.size = { 96, 80, 48 };
  tfad::CompressVolume(Voxels().data(), volume, {}, path.string());
}

/** Options that fetch exactly the bytes asked for, and retry fast. */
tfad::HttpOptions
ExactOptions()
{
  tfad::HttpOptions options;
  options.multiRangeGap = 0;
  options.singleRangeGap = 0;
  options.openingBytes = 416; // the header alone
  options.attempts = 2;
  options.backoffMs = 10;
  return options;
}

/** An nginx serving one sidecar, x.tfad, with a reader of the same file on disk. */
struct Served
{
  Served()
    : folder(tfad::test::FreshTestFolder())
    , server(folder / "nginx", TFAD_NGINX)
  {
    WriteSidecar(server.Root() / "x.tfad");
  }
  /** A reader over HTTP; `source` is left pointing at its source. */
  std::unique_ptr<tfad::SidecarReader> Open(const std::string & location = "", const tfad::HttpOptions & options = ExactOptions())
  {
    auto http = std::make_unique<tfad::HttpSource>(server.Url("x.tfad", location), options);
    source = http.get();
    return std::make_unique<tfad::SidecarReader>(std::move(http));
  }
  std::uint64_t Fetched() const { return source->Counts().bytesFetched; }

  fs::path                 folder;
  tfad::test::NginxServer  server;
  const tfad::HttpSource * source = nullptr;
};

std::vector<std::int16_t>
DecodeWhole(const tfad::SidecarReader & reader)
{
  std::vector<std::int16_t> volume(reader.Header().geometry.VoxelCount());
  reader.DecodeVolume(Level::L16, volume.data());
  return volume;
}

tfad::LevelSelection
Selection(std::vector<Level> levels)
{
  tfad::LevelSelection selection;
  selection.precisions.assign(levels.size(), std::uint8_t(tfad::kExactPrecision));
  selection.standIns.assign(levels.size(), 0);
  selection.levels = std::move(levels);
  selection.Count();
  return selection;
}

/** The ranges every block at `level` (exact) reads, segment by segment, merged where one ends
 *  where the next begins (a block of one value stores nothing beyond L1), and their bytes. */
std::pair<std::size_t, std::uint64_t>
SelectedRanges(const tfad::SidecarReader & reader, Level level)
{
  std::size_t   ranges = 0;
  std::uint64_t end = 0, offset = reader.Header().sections[tfad::sidecar::Data].offset, bytes = 0;
  for (std::size_t b = 0; b < reader.Grid().BlockCount(); ++b)
  {
    for (std::size_t s = 0; s < tfad::kSegmentCount; ++s)
    {
      const std::uint64_t length = reader.SegmentLength(b, s);
      if (length > 0 && tfad::Reads(tfad::kSegments[s], level, tfad::kExactPrecision))
      {
        ranges += offset == end ? 0 : 1;
        end = offset + length;
        bytes += length;
      }
      offset += length;
    }
  }
  return { ranges, bytes };
}

/** Every block of `volume` holds what `local` decodes at `level`. */
void
ExpectResidentAt(const tfad::MultiresolutionVolume & volume, const tfad::SidecarReader & local, Level level)
{
  std::vector<std::int16_t> expected(tfad::SampleCount(level)), held(expected.size());
  for (std::size_t b = 0; b < local.Grid().BlockCount(); ++b)
  {
    local.DecodeBlockSamples(b, level, expected.data());
    tfad::MultiresolutionVolume::Load(level, volume.Samples(b), held.data());
    ASSERT_EQ(held, expected) << "block " << b;
  }
}

using Why = tfad::RemoteErrorCode;

/** What a failure must say, `expected` inside its message, and why: `why` is the RemoteCode of
 *  the RemoteError an opening throws, or for a read (the reader's CodecError) the LastFailure
 *  of `source`. */
void
ExpectThrowsWith(const std::function<void()> & run, const std::string & expected, Why why,
                 const tfad::HttpSource * source = nullptr)
{
  try
  {
    run();
    ADD_FAILURE() << "no exception; expected one saying: " << expected;
  }
  catch (const tfad::RemoteError & e)
  {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    EXPECT_EQ(int(e.RemoteCode()), int(why)) << e.what();
    EXPECT_EQ(e.Code(), tfad::CodecErrorCode::Io);
  }
  catch (const tfad::CodecError & e)
  {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    ASSERT_NE(source, nullptr) << "a read failed; its source tells why: " << e.what();
    ASSERT_TRUE(source->LastFailure()) << e.what();
    EXPECT_EQ(int(*source->LastFailure()), int(why)) << e.what();
  }
}
} // namespace

TEST(HttpSource, ReadsBitExactlyWhatTheFileHolds)
{
  Served     served;
  const auto remote = served.Open();
  const tfad::SidecarReader local((served.server.Root() / "x.tfad").string());
  EXPECT_EQ(remote->Path(), served.server.Url("x.tfad"));
  EXPECT_EQ(served.source->Size(), fs::file_size(served.server.Root() / "x.tfad"));
  EXPECT_FALSE(served.source->ETag().empty());
  EXPECT_EQ(remote->Grid().BlockCount(), local.Grid().BlockCount());
  // Opening reads the header, then everything before the block data in one request.
  EXPECT_EQ(served.Fetched(), remote->Header().sections[tfad::sidecar::Data].offset);
  EXPECT_EQ(served.source->Counts().requests, 2u);
  EXPECT_EQ(DecodeWhole(*remote), DecodeWhole(local)); // the fingerprint is checked too
  EXPECT_EQ(served.Fetched(), served.source->Size());
  EXPECT_TRUE(served.source->MultiRange());
}

TEST(HttpSource, FetchesOnlyThePartsASelectionAdds)
{
  Served                      served;
  const auto                  reader = served.Open();
  const std::size_t           blocks = reader->Grid().BlockCount();
  tfad::MultiresolutionVolume volume(reader->Grid());
  const std::uint64_t         opened = served.Fetched();

  // Every block at L4: exactly their L4 prefixes.
  const auto          coarse = Selection(std::vector<Level>(blocks, Level::L4));
  std::uint64_t       expected = 0;
  for (std::size_t b = 0; b < blocks; ++b)
  {
    expected += reader->PrefixLength(b, Level::L4);
  }
  auto update = tfad::UpdateMultiresolutionVolume(*reader, coarse, volume);
  EXPECT_EQ(update.decoded, blocks);
  EXPECT_EQ(served.Fetched() - opened, expected);
  const auto requests = served.source->Counts().requests;

  // Every other block up to L16: only what L16 adds to their L4 prefixes.
  std::vector<Level> mixed(blocks, Level::L4);
  expected = 0;
  for (std::size_t b = 0; b < blocks; b += 2)
  {
    mixed[b] = Level::L16;
    expected += reader->PrefixLength(b, Level::L16) - reader->PrefixLength(b, Level::L4);
  }
  const std::uint64_t before = served.Fetched();
  update = tfad::UpdateMultiresolutionVolume(*reader, Selection(mixed), volume);
  EXPECT_EQ(update.decoded, (blocks + 1) / 2);
  EXPECT_EQ(served.Fetched() - before, expected);
  EXPECT_GT(served.source->Counts().requests, requests);

  // Back to L4: reduced from what is resident, nothing fetched, no request.
  const auto again = served.source->Counts();
  update = tfad::UpdateMultiresolutionVolume(*reader, coarse, volume);
  EXPECT_EQ(update.reduced, (blocks + 1) / 2);
  EXPECT_EQ(served.source->Counts().bytesFetched, again.bytesFetched);
  EXPECT_EQ(served.source->Counts().requests, again.requests);
}

TEST(HttpSource, AViewpointChangeFetchesAtMostWhatItAdds)
{
  Served                      served;
  const auto                  reader = served.Open();
  tfad::LodSelector           selector(*reader);
  tfad::SelectionRequest      request;
  request.transferFunction =
    tfad::TransferFunction("dense", { { 300, 1, 0.4, 0.3 }, { 600, 1, 1, 1 } }, { { 200, 0 }, { 500, 0.6 } });
  request.ratio = 12; // the budget binds: the view decides
  request.occlusion = tfad::OcclusionMode::On;
  tfad::MultiresolutionVolume volume(reader->Grid());
  const auto                  first = selector.Select(request).selection;
  tfad::UpdateMultiresolutionVolume(*reader, first, volume);
  const std::uint64_t before = served.Fetched();
  request.viewDirection = { 0, 0, 1 };
  const auto second = selector.Select(request).selection;
  // At most the parts of blocks read finer than before (a prefix already fetched is not fetched again).
  std::uint64_t added = 0;
  for (std::size_t b = 0; b < second.levels.size(); ++b)
  {
    if (second.levels[b] != Level::Discarded)
    {
      const std::uint64_t now = reader->PrefixLength(b, second.levels[b], second.precisions[b]);
      const std::uint64_t was =
        first.levels[b] == Level::Discarded ? 0 : reader->PrefixLength(b, first.levels[b], first.precisions[b]);
      added += now > was ? now - was : 0;
    }
  }
  tfad::UpdateMultiresolutionVolume(*reader, second, volume);
  EXPECT_LE(served.Fetched() - before, added);
  EXPECT_TRUE(first.levels != second.levels || first.precisions != second.precisions); // the view matters here
  // The first view again: all of it is cached.
  request.viewDirection = { 0, 1, 0 };
  const std::uint64_t cached = served.Fetched();
  tfad::UpdateMultiresolutionVolume(*reader, selector.Select(request).selection, volume);
  EXPECT_EQ(served.Fetched(), cached);
}

TEST(HttpSource, ManyRangesGoInOneRequestOrOneByOneWhereTheServerTakesOne)
{
  Served              served;
  const std::uint64_t size = fs::file_size(served.server.Root() / "x.tfad");
  for (const std::string location : { "", "single/" })
  {
    SCOPED_TRACE(location);
    const auto         reader = served.Open(location);
    const std::size_t  blocks = reader->Grid().BlockCount();
    std::vector<Level> levels(blocks, Level::L2); // one range per block: their prefixes are apart
    const auto         before = served.source->Counts();
    tfad::MultiresolutionVolume volume(reader->Grid());
    tfad::UpdateMultiresolutionVolume(*reader, Selection(levels), volume);
    const auto after = served.source->Counts();
    const auto [ranges, bytes] = SelectedRanges(*reader, Level::L2);
    ASSERT_GT(ranges, 20u);
    ASSERT_LE(ranges, 200u);      // one request's worth
    ASSERT_LT(bytes, 64u * 1024); // and below the size at which requests are split
    if (location.empty())
    {
      EXPECT_TRUE(served.source->MultiRange());
      EXPECT_EQ(after.requests - before.requests, 1u);
    }
    else
    {
      // The multi-range request is answered whole (and stopped), then each range alone.
      EXPECT_FALSE(served.source->MultiRange());
      EXPECT_EQ(after.requests - before.requests, 1 + ranges);
    }
    EXPECT_EQ(after.bytesFetched - before.bytesFetched, bytes);
    EXPECT_LT(after.bodyBytes, size);
    ExpectResidentAt(volume, tfad::SidecarReader((served.server.Root() / "x.tfad").string()), Level::L2);
  }
}

TEST(HttpSource, DefaultsCoalesceSmallGapsAndStayNearTheSelectedBytes)
{
  Served                      served;
  tfad::HttpOptions           options; // the defaults, as tfad uses them
  const auto                  reader = served.Open("", options);
  const std::size_t           blocks = reader->Grid().BlockCount();
  tfad::MultiresolutionVolume volume(reader->Grid());
  const auto                  opened = served.source->Counts();
  const auto [ranges, selected] = SelectedRanges(*reader, Level::L8);
  tfad::UpdateMultiresolutionVolume(*reader, Selection(std::vector<Level>(blocks, Level::L8)), volume);
  const auto fetched = served.source->Counts();
  // The gaps fetched cost little (the opening may already hold a few of the parts) ...
  EXPECT_LE(double(fetched.bytesFetched - opened.bytesFetched), 1.02 * double(selected));
  EXPECT_GE(fetched.bytesFetched - opened.bytesFetched + 65536, selected);
  // ... and a multipart part's framing (boundary, type, range) is about a hundred bytes.
  EXPECT_LE(fetched.bodyBytes - opened.bodyBytes, fetched.bytesFetched - opened.bytesFetched + 120 * ranges);
  EXPECT_EQ(fetched.requests - opened.requests, 1u);
}

TEST(HttpSource, ErrorsNameTheUrlAndWhatTheServerSaid)
{
  Served            served;
  const std::string missing = served.server.Url("missing.tfad");
  ExpectThrowsWith([&] { tfad::HttpSource source(missing, ExactOptions()); },
                   missing + ": header: bytes 0-415: not found (HTTP 404)", Why::HttpStatus);
  const std::string denied = served.server.Url("x.tfad", "private/");
  ExpectThrowsWith([&] { tfad::HttpSource source(denied, ExactOptions()); },
                   denied + ": header: bytes 0-415: access denied (HTTP 403)", Why::HttpStatus);
  const std::string noRanges = served.server.Url("x.tfad", "norange/");
  ExpectThrowsWith([&] { tfad::HttpSource source(noRanges, ExactOptions()); },
                   noRanges + ": header: the server ignores byte ranges (HTTP 200 to a Range request); download the "
                              "file and open the copy",
                   Why::NoByteRanges);
  // Nothing listening: refused, retried, then a clear failure.
  served.server.Stop();
  ExpectThrowsWith([&] { tfad::HttpSource source(served.server.Url("x.tfad"), ExactOptions()); },
                   "Couldn't connect to server", Why::Connection);
  ExpectThrowsWith([&] { tfad::HttpSource source(served.server.Url("x.tfad"), ExactOptions()); }, "(after 2 attempts)",
                   Why::Connection);
}

TEST(HttpSource, AServerStoppingBetweenOrDuringReadsFailsNamingTheUrl)
{
  Served     served;
  const auto reader = served.Open();
  served.server.Stop();
  EXPECT_FALSE(served.source->LastFailure());
  ExpectThrowsWith([&] { DecodeWhole(*reader); }, served.server.Url("x.tfad") + ": data: bytes ", Why::Connection,
                   served.source);
  ExpectThrowsWith([&] { DecodeWhole(*reader); }, "Couldn't connect to server", Why::Connection, served.source);

  // Stopped while a slow transfer runs (100 KB/s per connection: the file takes seconds).
  tfad::test::NginxServer slow(served.folder / "slow", TFAD_NGINX, "100k");
  WriteSidecar(slow.Root() / "x.tfad");
  auto         http = std::make_unique<tfad::HttpSource>(slow.Url("x.tfad", "slow/"), ExactOptions());
  const auto * slowSource = http.get();
  const tfad::SidecarReader remote(std::move(http));
  const std::uint64_t requestsAtOpening = slowSource->Counts().requests;
  auto                decoding = std::async(std::launch::async, [&] { DecodeWhole(remote); });
  // Stopped once the decode's first request is on its way (the whole file takes seconds).
  while (slowSource->Counts().requests == requestsAtOpening &&
         decoding.wait_for(std::chrono::milliseconds(5)) == std::future_status::timeout)
  {
  }
  ASSERT_EQ(decoding.wait_for(std::chrono::seconds(0)), std::future_status::timeout); // still reading
  slow.Stop();
  ExpectThrowsWith([&] { decoding.get(); }, slow.Url("x.tfad", "slow/") + ": data: bytes ", Why::Connection, slowSource);
}

TEST(HttpSource, AFileReplacedOnTheServerIsDetected)
{
  Served     served;
  const auto reader = served.Open();
  // Another volume under the same name, with a later modification time (nginx's ETag is
  // modification time and size).
  const fs::path path = served.server.Root() / "x.tfad";
  {
    tfad::VolumeDescription volume;
    volume.geometry.size = { 96, 80, 48 };
    std::vector<std::int16_t> voxels = Voxels();
    std::reverse(voxels.begin(), voxels.end());
    tfad::CompressVolume(voxels.data(), volume, {}, (served.folder / "other.tfad").string());
    fs::rename(served.folder / "other.tfad", path);
    fs::last_write_time(path, fs::last_write_time(path) + std::chrono::seconds(10));
  }
  ExpectThrowsWith([&] { DecodeWhole(*reader); },
                   "changed on the server since it was opened (HTTP 412: its ETag no longer matches)", Why::Changed,
                   served.source);
}

namespace
{
/** A server that answers one range per request, and fails the first `faulty` requests after
 *  the one at opening: cuts their bodies short, or sends nothing until the client gives up. */
class FaultyServer
{
public:
  enum class Fault
  {
    Truncate,
    Stall,
    Endless, ///< a body that never ends, announced as 1 TiB
    Trickle  ///< the right body at 10 bytes a second
  };
  FaultyServer(std::vector<std::uint8_t> file, Fault fault, int faulty, bool atOpening = false)
    : m_File(std::move(file))
    , m_Fault(fault)
    , m_First(atOpening ? 0 : 1)
    , m_Faulty(faulty)
  {
    m_Listen = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    ::bind(m_Listen, reinterpret_cast<sockaddr *>(&address), sizeof address);
    ::listen(m_Listen, 16);
    ::getsockname(m_Listen, reinterpret_cast<sockaddr *>(&address), &length);
    m_Port = ntohs(address.sin_port);
    m_Thread = std::thread([this] { Serve(); });
  }
  ~FaultyServer()
  {
    m_Stop = true;
    m_Thread.join();
    ::close(m_Listen);
  }
  std::string Url() const { return "http://127.0.0.1:" + std::to_string(m_Port) + "/x.tfad"; }
  int         Requests() const { return m_Requests; }

private:
  void Serve()
  {
    while (!m_Stop)
    {
      pollfd waiting{ m_Listen, POLLIN, 0 };
      if (::poll(&waiting, 1, 20) <= 0)
      {
        continue;
      }
      const int   connection = ::accept(m_Listen, nullptr, nullptr);
      std::string request;
      char        buffer[4096];
      while (request.find("\r\n\r\n") == std::string::npos)
      {
        const ssize_t n = ::recv(connection, buffer, sizeof buffer, 0);
        if (n <= 0)
          break;
        request.append(buffer, std::size_t(n));
      }
      const std::size_t range = request.find("Range: bytes=");
      std::uint64_t     first = 0, last = 0;
      if (range != std::string::npos)
      {
        std::sscanf(request.c_str() + range, "Range: bytes=%lu-%lu", &first, &last);
      }
      last = std::min<std::uint64_t>(last, m_File.size() - 1);
      const std::uint64_t length = last - first + 1;
      const int           index = m_Requests++;
      const bool          faulty = index >= m_First && index < m_First + m_Faulty;
      if (faulty && m_Fault == Fault::Stall)
      {
        // Read nothing more and send nothing until the client hangs up (or the test ends).
        pollfd hangUp{ connection, POLLIN, 0 };
        while (!m_Stop && ::poll(&hangUp, 1, 20) == 0)
        {
        }
        ::close(connection);
        continue;
      }
      const bool          endless = faulty && m_Fault == Fault::Endless;
      const std::string   head = "HTTP/1.1 206 Partial Content\r\nContent-Range: bytes " + std::to_string(first) + "-" +
                               std::to_string(last) + "/" + std::to_string(m_File.size()) +
                               "\r\nContent-Length: " + std::to_string(endless ? std::uint64_t(1) << 40 : length) +
                               "\r\nETag: \"fixed\"\r\nConnection: close\r\n\r\n";
      ::send(connection, head.data(), head.size(), MSG_NOSIGNAL);
      if (endless || (faulty && m_Fault == Fault::Trickle))
      {
        SendUntilHungUp(connection, first, length, endless);
      }
      else
      {
        ::send(connection, m_File.data() + first, std::size_t(faulty ? length / 2 : length), MSG_NOSIGNAL);
      }
      ::close(connection);
    }
  }

  /** Endless: 64 KiB after 64 KiB for ever; else the range, 10 bytes a second. Until the
   *  client hangs up or the test ends. */
  void SendUntilHungUp(int connection, std::uint64_t first, std::uint64_t length, bool endless)
  {
    const std::vector<std::uint8_t> chunk(65536, 0x55);
    for (std::uint64_t sent = 0; !m_Stop && (endless || sent < length);)
    {
      const std::size_t n = endless ? chunk.size() : std::size_t(std::min<std::uint64_t>(10, length - sent));
      if (::send(connection, endless ? chunk.data() : m_File.data() + first + sent, n, MSG_NOSIGNAL) <= 0)
      {
        return;
      }
      sent += n;
      if (!endless)
      {
        for (int tick = 0; tick < 10 && !m_Stop; ++tick)
        {
          std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
      }
    }
  }

  std::vector<std::uint8_t> m_File;
  Fault                     m_Fault;
  int                       m_First;
  int                       m_Faulty;
  int                       m_Listen = -1;
  int                       m_Port = 0;
  std::atomic<int>          m_Requests{ 0 };
  std::atomic<bool>         m_Stop{ false };
  std::thread               m_Thread;
};

std::vector<std::uint8_t>
SidecarBytes(const fs::path & folder)
{
  WriteSidecar(folder / "x.tfad");
  std::ifstream in(folder / "x.tfad", std::ios::binary);
  return { std::istreambuf_iterator<char>(in), {} };
}

/** For FaultyServer: one range per request. */
tfad::HttpOptions
OneRangeOptions()
{
  tfad::HttpOptions options = ExactOptions();
  options.rangesPerRequest = 1;
  return options;
}
} // namespace

TEST(HttpSource, ATruncatedResponseIsRetriedThenFails)
{
  const fs::path    folder = tfad::test::FreshTestFolder();
  const auto        bytes = SidecarBytes(folder);
  tfad::HttpOptions options = OneRangeOptions();
  options.attempts = 3;
  {
    // Cut once: the retry reads it whole.
    FaultyServer server(bytes, FaultyServer::Fault::Truncate, 1);
    auto             http = std::make_unique<tfad::HttpSource>(server.Url(), options);
    const auto *     source = http.get();
    const tfad::SidecarReader reader(std::move(http));
    EXPECT_EQ(source->Counts().retries, 1u);
    EXPECT_EQ(DecodeWhole(reader), DecodeWhole(tfad::SidecarReader((folder / "x.tfad").string())));
  }
  {
    // Cut every time: three attempts, then the reader fails naming the URL and the cause.
    FaultyServer server(bytes, FaultyServer::Fault::Truncate, 1000);
    try
    {
      tfad::SidecarReader reader(std::make_unique<tfad::HttpSource>(server.Url(), options));
      ADD_FAILURE() << "read a file whose every response is cut short";
    }
    catch (const tfad::CodecError & e)
    {
      EXPECT_NE(std::string(e.what()).find(server.Url() + ": tables: bytes 416-"), std::string::npos) << e.what();
    }
  }
  {
    // The source says why: truncated.
    FaultyServer              server(bytes, FaultyServer::Fault::Truncate, 1000);
    const tfad::HttpSource    source(server.Url(), options);
    std::vector<std::uint8_t> tables(100);
    const tfad::ByteSource::Failure failure = source.ReadAt(416, tables.size(), tables.data());
    EXPECT_EQ(failure.code, tfad::CodecErrorCode::Io);
    EXPECT_NE(failure.text.find("the response ended early (truncated) (after 3 attempts)"), std::string::npos) << failure.text;
    ASSERT_TRUE(source.LastFailure());
    EXPECT_EQ(*source.LastFailure(), Why::Truncated);
  }
}

TEST(SidecarLocation, TellsUrlsAndSidecarsApart)
{
  EXPECT_TRUE(tfad::IsUrl("http://host/x.tfad"));
  EXPECT_TRUE(tfad::IsUrl("HTTPS://host/x"));
  EXPECT_FALSE(tfad::IsUrl("ftp://host/x.tfad"));
  EXPECT_FALSE(tfad::IsUrl("http:/x.tfad"));
  EXPECT_FALSE(tfad::IsUrl("/data/http://x"));
  EXPECT_TRUE(tfad::NamesSidecar("https://bucket.s3.example.com/ct/x.TFAD?X-Amz-Signature=abc#frag"));
  EXPECT_FALSE(tfad::NamesSidecar("https://host/x.tfad/series?y"));
  EXPECT_TRUE(tfad::NamesSidecar("local/x.tfad"));
  EXPECT_FALSE(tfad::NamesSidecar("local/x.tfad?"));
}

TEST(SidecarLocation, CredentialsInAUrlAreNeverShown)
{
  EXPECT_EQ(tfad::RedactedLocation("https://ann:s3cret@host:8443/ct/x.tfad?a=b@c"), "https://***@host:8443/ct/x.tfad?a=b@c");
  EXPECT_EQ(tfad::RedactedLocation("http://TOKEN@host/x.tfad"), "http://***@host/x.tfad");
  EXPECT_EQ(tfad::RedactedLocation("http://host/x@y.tfad"), "http://host/x@y.tfad");
  EXPECT_EQ(tfad::RedactedLocation("local/ann:pw@x.tfad"), "local/ann:pw@x.tfad");
  // In the messages of a failed opening, and in the reader's path.
  Served            served;
  const std::string url = served.server.Url("missing.tfad");
  const std::string withPassword = "http://ann:s3cret@" + url.substr(std::string("http://").size());
  try
  {
    tfad::HttpSource source(withPassword, ExactOptions());
    ADD_FAILURE() << "opened a missing file";
  }
  catch (const tfad::RemoteError & e)
  {
    EXPECT_EQ(std::string(e.what()).find("s3cret"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(tfad::RedactedLocation(withPassword) + ": header: ", 0), 0u) << e.what();
  }
  const std::string good = served.server.Url("x.tfad");
  const tfad::SidecarReader reader(std::make_unique<tfad::HttpSource>("http://ann:s3cret@" + good.substr(7), ExactOptions()));
  EXPECT_EQ(reader.Path(), "http://***@" + good.substr(7));
}

TEST(HttpSource, AServerThatGoesSilentTimesOutAndIsRetried)
{
  const fs::path    folder = tfad::test::FreshTestFolder();
  const auto        bytes = SidecarBytes(folder);
  tfad::HttpOptions options = OneRangeOptions();
  options.stallSeconds = 1;
  {
    // Silent once: the second attempt opens the file.
    FaultyServer server(bytes, FaultyServer::Fault::Stall, 1, true);
    const tfad::HttpSource source(server.Url(), options);
    EXPECT_EQ(source.Counts().retries, 1u);
    EXPECT_EQ(source.Size(), bytes.size());
  }
  {
    FaultyServer server(bytes, FaultyServer::Fault::Stall, 1000, true);
    ExpectThrowsWith([&] { tfad::HttpSource source(server.Url(), options); },
                     server.Url() + ": header: bytes 0-415: Timeout was reached", Why::Connection);
  }
}

TEST(HttpSource, AServerAnsweringOneRangeOfManyIsAskedRangeByRange)
{
  // FaultyServer without faults answers the first range of a request only (as some object
  // stores do): the source notices the rest unanswered and goes on one range per request.
  const fs::path folder = tfad::test::FreshTestFolder();
  FaultyServer   server(SidecarBytes(folder), FaultyServer::Fault::Truncate, 0);
  auto           http = std::make_unique<tfad::HttpSource>(server.Url(), ExactOptions());
  const auto *   source = http.get();
  const tfad::SidecarReader   reader(std::move(http));
  tfad::MultiresolutionVolume volume(reader.Grid());
  EXPECT_TRUE(source->MultiRange());
  tfad::UpdateMultiresolutionVolume(reader, Selection(std::vector<Level>(reader.Grid().BlockCount(), Level::L2)), volume);
  EXPECT_FALSE(source->MultiRange());
  ExpectResidentAt(volume, tfad::SidecarReader((folder / "x.tfad").string()), Level::L2);
}

TEST(HttpSource, AHostileServerCannotHoldTheReaderOrItsMemory)
{
  const fs::path    folder = tfad::test::FreshTestFolder();
  const auto        bytes = SidecarBytes(folder);
  tfad::HttpOptions options = OneRangeOptions();
  options.attempts = 2;
  options.stallSeconds = 1;
  {
    // An endless body announced as 1 TiB: cut at what the range asks for, not buffered.
    FaultyServer server(bytes, FaultyServer::Fault::Endless, 1000, true);
    ExpectThrowsWith([&] { tfad::HttpSource source(server.Url(), options); },
                     server.Url() + ": header: bytes 0-415: the server sent more than the 1952 bytes these ranges and "
                                    "their framing take",
                     Why::BadResponse);
  }
  {
    // The right bytes at 10 a second: below the minimum rate, given up after the retries.
    FaultyServer server(bytes, FaultyServer::Fault::Trickle, 1000, true);
    const auto   start = std::chrono::steady_clock::now();
    ExpectThrowsWith([&] { tfad::HttpSource source(server.Url(), options); }, "(after 2 attempts)", Why::Connection);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
  }
  {
    // A read's overall deadline, whatever its requests do.
    FaultyServer server(bytes, FaultyServer::Fault::Trickle, 1000, true);
    options.stallSeconds = 30;
    options.fetchSeconds = 1;
    ExpectThrowsWith([&] { tfad::HttpSource source(server.Url(), options); },
                     "no answer within 1 s (HttpOptions::fetchSeconds), retries included", Why::Connection);
  }
}
