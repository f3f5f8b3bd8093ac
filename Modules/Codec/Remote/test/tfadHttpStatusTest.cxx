// What the remote reader does with each kind of answer a server can give that nginx does not
// give on its own: transient statuses retried, permanent ones failing at once and naming the
// status, a 206 without Content-Range, an ETag that changes without a 412, redirects, and the
// number of requests it keeps in flight.
#include "tfadRemoteTestSupport.h"
#include "tfadTestFolder.h"
#include "tfadThrownError.h"

#include <gtest/gtest.h>

namespace
{
using namespace tfad::test;
using tfad::Level;
using Why = tfad::RemoteErrorCode;

/** A reader of the file on disk beside the one served, to compare with. */
std::vector<std::int16_t>
DecodedOnDisk(const fs::path & folder)
{
  return DecodeWhole(tfad::SidecarReader((folder / "x.tfad").string()));
}
} // namespace

TEST(HttpStatus, TransientStatusesAreRetriedThenTheFileReadsWhole)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  const auto     bytes = SidecarBytes(folder);
  for (const std::string status : { "500 Internal Server Error", "503 Service Unavailable", "408 Request Timeout",
                                    "429 Too Many Requests" })
  {
    FaultyServer server(bytes, FaultyServer::Fault::Status, 1, false, status);
    auto         http = std::make_unique<tfad::HttpSource>(server.Url(), OneRangeOptions());
    const auto * source = http.get();
    const tfad::SidecarReader reader(std::move(http));
    EXPECT_EQ(source->Counts().retries, 1u) << status;
    EXPECT_EQ(DecodeWhole(reader), DecodedOnDisk(folder)) << status;
  }
  // Every time: the attempts run out, and the status is named.
  FaultyServer              server(bytes, FaultyServer::Fault::Status, 1000, false, "503 Service Unavailable");
  const tfad::HttpSource    source(server.Url(), OneRangeOptions());
  std::vector<std::uint8_t> tables(100);
  const tfad::ByteSource::Failure failure = source.ReadAt(416, tables.size(), tables.data());
  EXPECT_EQ(failure.code, tfad::CodecErrorCode::Io);
  EXPECT_NE(failure.text.find("bytes 416-515: HTTP 503 (after 2 attempts)"), std::string::npos) << failure.text;
  ASSERT_TRUE(source.LastFailure());
  EXPECT_EQ(*source.LastFailure(), Why::HttpStatus);
  EXPECT_EQ(server.Requests(), 3); // the opening, then two attempts
}

TEST(HttpStatus, PermanentStatusesAtOpeningFailAtOnceNamingTheStatus)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  const auto     bytes = SidecarBytes(folder);
  for (const auto & [status, says] : { std::pair{ "401 Unauthorized", "access denied (HTTP 401: credentials needed)" },
                                       std::pair{ "410 Gone", "gone (HTTP 410)" },
                                       std::pair{ "400 Bad Request", "HTTP 400" } })
  {
    FaultyServer server(bytes, FaultyServer::Fault::Status, 1000, true, status);
    ExpectThrowsWith([&] { tfad::HttpSource source(server.Url(), OneRangeOptions()); },
                     server.Url() + ": header: bytes 0-415: " + says, Why::HttpStatus);
    EXPECT_EQ(server.Requests(), 1) << status; // not retried
  }
}

TEST(HttpStatus, A416AtOpeningIsAnEmptyFileOrABrokenServer)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  const auto     bytes = SidecarBytes(folder);
  {
    // Range Not Satisfiable with the size: the file is empty, and the reader says what it says
    // of an empty file on disk.
    FaultyServer server(bytes, FaultyServer::Fault::Status, 1000, true, "416 Range Not Satisfiable\r\nContent-Range: bytes */0");
    auto         http = std::make_unique<tfad::HttpSource>(server.Url(), OneRangeOptions());
    EXPECT_EQ(http->Size(), 0u);
    std::ofstream(folder / "empty.tfad").flush();
    const auto local = ThrownError<tfad::CodecError>([&] { tfad::SidecarReader((folder / "empty.tfad").string()); });
    const auto remote = ThrownError<tfad::CodecError>([&] { tfad::SidecarReader reader(std::move(http)); });
    ASSERT_TRUE(local && remote);
    EXPECT_EQ(remote->first, local->first);
    EXPECT_EQ(remote->second, server.Url() + ": header: bad magic: not a .tfad file");
  }
  {
    FaultyServer server(bytes, FaultyServer::Fault::Status, 1000, true, "416 Range Not Satisfiable");
    ExpectThrowsWith([&] { tfad::HttpSource source(server.Url(), OneRangeOptions()); },
                     server.Url() + ": header: the server answered HTTP 416 without the file's size",
                     Why::BadResponse);
  }
  {
    // After the opening a 416 means the file no longer holds the bytes: it changed.
    FaultyServer              server(bytes, FaultyServer::Fault::Status, 1000, false, "416 Range Not Satisfiable");
    const tfad::HttpSource    source(server.Url(), OneRangeOptions());
    std::vector<std::uint8_t> tables(100);
    const tfad::ByteSource::Failure failure = source.ReadAt(416, tables.size(), tables.data());
    EXPECT_NE(failure.text.find("changed on the server since it was opened (HTTP 416: it no longer holds the bytes asked)"),
              std::string::npos)
      << failure.text;
    EXPECT_EQ(server.Requests(), 2);
  }
}

TEST(HttpStatus, A206WithoutContentRangeIsRefused)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  FaultyServer   server(SidecarBytes(folder), FaultyServer::Fault::NoContentRange, 1000, true);
  ExpectThrowsWith([&] { tfad::HttpSource source(server.Url(), OneRangeOptions()); },
                   server.Url() + ": header: HTTP 206 without a valid Content-Range (\"\")", Why::BadResponse);
  EXPECT_EQ(server.Requests(), 1);
}

TEST(HttpStatus, AnETagChangeWithoutA412IsAChangedFile)
{
  // A server that ignores If-Match and answers from a replaced file: its ETag gives it away.
  const fs::path            folder = tfad::test::FreshTestFolder();
  FaultyServer              server(SidecarBytes(folder), FaultyServer::Fault::NewETag, 1000);
  const tfad::HttpSource    source(server.Url(), OneRangeOptions());
  std::vector<std::uint8_t> tables(100);
  const tfad::ByteSource::Failure failure = source.ReadAt(416, tables.size(), tables.data());
  EXPECT_NE(failure.text.find("changed on the server since it was opened (ETag \"fixed\", now \"other\")"), std::string::npos)
    << failure.text;
  ASSERT_TRUE(source.LastFailure());
  EXPECT_EQ(*source.LastFailure(), Why::Changed);
}

TEST(HttpStatus, RedirectsAreFollowed)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  FaultyServer   server(SidecarBytes(folder), FaultyServer::Fault::Redirect, 2, true); // the opening and the tables
  auto           http = std::make_unique<tfad::HttpSource>(server.Url(), OneRangeOptions());
  const auto *   source = http.get();
  const tfad::SidecarReader reader(std::move(http));
  EXPECT_EQ(DecodeWhole(reader), DecodedOnDisk(folder));
  EXPECT_EQ(source->Counts().retries, 0u);
  EXPECT_EQ(server.Requests(), int(source->Counts().requests) + 2); // each redirect is a request more
}

TEST(HttpStatus, AtMostTheConnectionsAskedForAreInFlight)
{
  // Every answer waits 50 ms, so requests sent together overlap on the server.
  const fs::path folder = tfad::test::FreshTestFolder();
  const auto     bytes = SidecarBytes(folder);
  for (const unsigned connections : { 4u, 1u })
  {
    FaultyServer      server(bytes, FaultyServer::Fault::Slow, 1000, true);
    tfad::HttpOptions options = OneRangeOptions();
    options.connections = connections;
    const tfad::SidecarReader   reader(std::make_unique<tfad::HttpSource>(server.Url(), options));
    tfad::MultiresolutionVolume volume(reader.Grid());
    const std::vector<Level>    levels = AlternatingL2AndL1(reader.Grid().BlockCount());
    tfad::UpdateMultiresolutionVolume(reader, Selection(levels), volume);
    ExpectResidentAt(volume, tfad::SidecarReader((folder / "x.tfad").string()), levels);
    EXPECT_GT(server.Requests(), 8);
    EXPECT_EQ(server.MostWaiting(), int(connections));
  }
}
