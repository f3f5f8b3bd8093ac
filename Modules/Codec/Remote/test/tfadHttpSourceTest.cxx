#include "tfadHttpSource.h"
#include "tfadLodSelector.h"
#include "tfadNginxServer.h"
#include "tfadRemoteTestSupport.h"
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
using namespace tfad::test;
namespace fs = std::filesystem;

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

/** The ranges block b at levels[b] (exact) reads, in the file's order, merged where one ends
 *  where the next begins (a block of one value stores nothing beyond L1), and their bytes. */
std::pair<std::size_t, std::uint64_t>
SelectedRanges(const tfad::SidecarReader & reader, const std::vector<Level> & levels)
{
  std::size_t   ranges = 0;
  std::uint64_t end = 0, offset = reader.Header().sections[tfad::sidecar::Data].offset, bytes = 0;
  tfad::sidecar::ForEachStoredSegment(0, levels.size(), reader.Header().BlocksPerGroup(), [&](std::size_t b, std::size_t s) {
    const std::uint64_t length = reader.SegmentLength(b, s);
    if (length > 0 && tfad::Reads(tfad::kSegments[s], levels[b], tfad::kExactPrecision))
    {
      ranges += offset == end ? 0 : 1;
      end = offset + length;
      bytes += length;
    }
    offset += length;
  });
  return { ranges, bytes };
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
    const std::vector<Level> levels = AlternatingL2AndL1(blocks);
    const auto               before = served.source->Counts();
    tfad::MultiresolutionVolume volume(reader->Grid());
    tfad::UpdateMultiresolutionVolume(*reader, Selection(levels), volume);
    const auto after = served.source->Counts();
    const auto [ranges, bytes] = SelectedRanges(*reader, levels);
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
    ExpectResidentAt(volume, tfad::SidecarReader((served.server.Root() / "x.tfad").string()), levels);
  }
}

TEST(HttpSource, BlocksAtOneStateAreOneRangeOfTheFile)
{
  // Version 5 stores segment 0 of every block, then segment 1 of every block, ...: every block
  // at L4 reads segments 0 to 2 of all blocks, one run of the file, in one range of one request.
  Served                      served;
  const auto                  reader = served.Open();
  const std::vector<Level>    levels(reader->Grid().BlockCount(), Level::L4);
  tfad::MultiresolutionVolume volume(reader->Grid());
  const auto                  before = served.source->Counts();
  tfad::UpdateMultiresolutionVolume(*reader, Selection(levels), volume);
  const auto after = served.source->Counts();
  const auto [ranges, bytes] = SelectedRanges(*reader, levels);
  EXPECT_EQ(ranges, 1u);
  EXPECT_EQ(after.requests - before.requests, 1u);
  EXPECT_EQ(after.ranges - before.ranges, 1u);
  EXPECT_EQ(after.bytesFetched - before.bytesFetched, bytes);
  ExpectResidentAt(volume, tfad::SidecarReader((served.server.Root() / "x.tfad").string()), levels);
}

TEST(HttpSource, DefaultsCoalesceSmallGapsAndStayNearTheSelectedBytes)
{
  Served                      served;
  tfad::HttpOptions           options; // the defaults, as tfad uses them
  const auto                  reader = served.Open("", options);
  const std::size_t           blocks = reader->Grid().BlockCount();
  tfad::MultiresolutionVolume volume(reader->Grid());
  const auto                  opened = served.source->Counts();
  const auto [ranges, selected] = SelectedRanges(*reader, std::vector<Level>(blocks, Level::L8));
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
  // (After the section and range comes libcurl's own wording, which is not ours to pin.)
  ExpectThrowsWith([&] { tfad::HttpSource source(served.server.Url("x.tfad"), ExactOptions()); },
                   served.server.Url("x.tfad") + ": header: bytes 0-415: ", Why::Connection);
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
  ExpectThrowsWith([&] { DecodeWhole(*reader); }, "(after 2 attempts)", Why::Connection, served.source);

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
                     server.Url() + ": header: bytes 0-415: ", Why::Connection);
  }
}

TEST(HttpSource, AServerAnsweringOneRangeOfManyIsAskedRangeByRange)
{
  // FaultyServer without faults answers the first range of a request only (as some object
  // stores do): the source notices the rest unanswered and goes on one range per request.
  const fs::path folder = tfad::test::FreshTestFolder();
  FaultyServer   server(SidecarBytes(folder), FaultyServer::Fault::None, 0);
  auto           http = std::make_unique<tfad::HttpSource>(server.Url(), ExactOptions());
  const auto *   source = http.get();
  const tfad::SidecarReader   reader(std::move(http));
  tfad::MultiresolutionVolume volume(reader.Grid());
  EXPECT_TRUE(source->MultiRange());
  const std::vector<Level>    levels = AlternatingL2AndL1(reader.Grid().BlockCount());
  tfad::UpdateMultiresolutionVolume(reader, Selection(levels), volume);
  EXPECT_FALSE(source->MultiRange());
  ExpectResidentAt(volume, tfad::SidecarReader((folder / "x.tfad").string()), levels);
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

TEST(HttpSource, HttpsReadsOnlyFromAServerItsCertificateAuthoritiesVouchFor)
{
  const fs::path          folder = tfad::test::FreshTestFolder();
  tfad::test::NginxServer server(folder / "nginx", TFAD_NGINX, "200k", true);
  WriteSidecar(server.Root() / "x.tfad");
  const std::string url = server.Url("x.tfad");
  ASSERT_EQ(url.rfind("https://", 0), 0u) << url;
  // A self-signed certificate the system does not know: refused, naming why.
  tfad::HttpOptions options = ExactOptions();
  ExpectThrowsWith([&] { tfad::HttpSource source(url, options); },
                   url + ": header: bytes 0-415: the server's certificate is not trusted (the system's certificate "
                         "store, or HttpOptions::certificateAuthorities) (",
                   Why::Connection);
  // Trusted: read bit-exactly.
  options.certificateAuthorities = server.Certificate().string();
  const tfad::SidecarReader reader(std::make_unique<tfad::HttpSource>(url, options));
  EXPECT_EQ(DecodeWhole(reader), DecodeWhole(tfad::SidecarReader((server.Root() / "x.tfad").string())));
}
