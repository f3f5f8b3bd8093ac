#ifndef tfadRemoteTestSupport_h
#define tfadRemoteTestSupport_h

// What the remote-reading tests share: a small sidecar, options that fetch exactly what is
// asked, the check of a failure's message and code, and a loopback server with the faults an
// nginx will not produce.
#include "tfadHttpSource.h"
#include "tfadSelectionDecoding.h"
#include "tfadSidecarReader.h"
#include "tfadSidecarWriter.h"

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace tfad::test
{
namespace fs = std::filesystem;

/** A 96 x 80 x 48 volume (stored = HU + 1024): a dense core in noisy soft tissue, air around. */
inline std::vector<std::int16_t>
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

inline void
WriteSidecar(const fs::path & path)
{
  tfad::VolumeDescription volume;
  volume.geometry.size = { 96, 80, 48 };
  tfad::CompressVolume(Voxels().data(), volume, {}, path.string());
}

/** Options that fetch exactly the bytes asked for, and retry fast. */
inline tfad::HttpOptions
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

inline std::vector<std::int16_t>
DecodeWhole(const tfad::SidecarReader & reader)
{
  std::vector<std::int16_t> volume(reader.Header().geometry.VoxelCount());
  reader.DecodeVolume(Level::L16, volume.data());
  return volume;
}

using Why = tfad::RemoteErrorCode;

/** What a failure must say, `expected` inside its message, and why: `why` is the RemoteCode of
 *  the RemoteError an opening throws, or for a read (the reader's CodecError) the LastFailure
 *  of `source`. */
inline void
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

inline tfad::LevelSelection
Selection(std::vector<tfad::Level> levels)
{
  tfad::LevelSelection selection;
  selection.precisions.assign(levels.size(), std::uint8_t(tfad::kExactPrecision));
  selection.standIns.assign(levels.size(), 0);
  selection.levels = std::move(levels);
  selection.Count();
  return selection;
}

/** Block b of `volume` holds what `local` decodes at levels[b]. */
inline void
ExpectResidentAt(const tfad::MultiresolutionVolume & volume, const tfad::SidecarReader & local,
                 const std::vector<tfad::Level> & levels)
{
  for (std::size_t b = 0; b < local.Grid().BlockCount(); ++b)
  {
    std::vector<std::int16_t> expected(tfad::SampleCount(levels[b])), held(expected.size());
    local.DecodeBlockSamples(b, levels[b], expected.data());
    tfad::MultiresolutionVolume::Load(levels[b], volume.Samples(b), held.data());
    ASSERT_EQ(held, expected) << "block " << b;
  }
}

/** Every block of `volume` holds what `local` decodes at `level`. */
inline void
ExpectResidentAt(const tfad::MultiresolutionVolume & volume, const tfad::SidecarReader & local, tfad::Level level)
{
  ExpectResidentAt(volume, local, std::vector<tfad::Level>(local.Grid().BlockCount(), level));
}

/** L2 and L1 block by block: the file stores segment 1 of every block side by side, so each L2
 *  block's segment 1 is a range of its own (where the L1 block beside it stores one). */
inline std::vector<tfad::Level>
AlternatingL2AndL1(std::size_t blocks)
{
  std::vector<tfad::Level> levels(blocks, tfad::Level::L1);
  for (std::size_t b = 0; b < blocks; b += 2)
  {
    levels[b] = tfad::Level::L2;
  }
  return levels;
}

/** A server that answers one range per request, each connection in a thread of its own, and
 *  gives the first `faulty` requests after the one at opening (or from the opening on) a fault. */
class FaultyServer
{
public:
  enum class Fault
  {
    None,           ///< the right range at once (every request after the faulty ones)
    Truncate,       ///< the body cut at half
    Stall,          ///< nothing sent until the client gives up
    Endless,        ///< a body that never ends, announced as 1 TiB
    Trickle,        ///< the right body at 10 bytes a second
    Status,         ///< the status line and headers given (`status`), no body
    NoContentRange, ///< a 206 with the right body and no Content-Range
    NewETag,        ///< the right range under another ETag (a file replaced, and If-Match ignored)
    Redirect,       ///< a 302 to the same file; the request that follows it is answered
    Slow            ///< the right range after 50 ms (so that requests sent together overlap)
  };
  FaultyServer(std::vector<std::uint8_t> file, Fault fault, int faulty, bool atOpening = false, std::string status = {})
    : m_File(std::move(file))
    , m_Fault(fault)
    , m_First(atOpening ? 0 : 1)
    , m_Faulty(faulty)
    , m_Status(std::move(status))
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
    for (std::thread & answer : m_Answers)
    {
      answer.join();
    }
    ::close(m_Listen);
  }
  std::string Url() const { return "http://127.0.0.1:" + std::to_string(m_Port) + "/x.tfad"; }
  /** Requests answered or being answered (a redirected one counts twice). */
  int Requests() const { return m_Requests; }
  /** The most requests waiting for their Slow answer at one time. */
  int MostWaiting() const { return m_MostWaiting; }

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
      const int connection = ::accept(m_Listen, nullptr, nullptr);
      m_Answers.emplace_back([this, connection] {
        Answer(connection);
        ::close(connection);
      });
    }
  }

  void Answer(int connection)
  {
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
    const Fault         fault = index >= m_First && index < m_First + m_Faulty ? m_Fault : Fault::None;
    if (fault == Fault::Stall)
    {
      // Read nothing more and send nothing until the client hangs up (or the test ends).
      pollfd hangUp{ connection, POLLIN, 0 };
      while (!m_Stop && ::poll(&hangUp, 1, 20) == 0)
      {
      }
      return;
    }
    if (fault == Fault::Status || fault == Fault::Redirect)
    {
      const std::string head = fault == Fault::Status ? "HTTP/1.1 " + m_Status
                                                      : "HTTP/1.1 302 Found\r\nLocation: /moved/x.tfad";
      Send(connection, head + "\r\nContent-Length: 0\r\nConnection: close\r\n\r\n");
      return;
    }
    const bool endless = fault == Fault::Endless;
    if (fault == Fault::Slow)
    {
      // Counted while it waits: once the answer is sent the client may ask again at once.
      const int now = ++m_Waiting;
      for (int most = m_MostWaiting; now > most && !m_MostWaiting.compare_exchange_weak(most, now);)
      {
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      --m_Waiting;
    }
    const std::string contentRange = fault == Fault::NoContentRange ? std::string()
                                     : "Content-Range: bytes " + std::to_string(first) + "-" + std::to_string(last) +
                                         "/" + std::to_string(m_File.size()) + "\r\n";
    Send(connection, "HTTP/1.1 206 Partial Content\r\n" + contentRange +
                       "Content-Length: " + std::to_string(endless ? std::uint64_t(1) << 40 : length) + "\r\nETag: \"" +
                       (fault == Fault::NewETag ? "other" : "fixed") + "\"\r\nConnection: close\r\n\r\n");
    if (endless || fault == Fault::Trickle)
    {
      SendUntilHungUp(connection, first, length, endless);
      return;
    }
    ::send(connection, m_File.data() + first, std::size_t(fault == Fault::Truncate ? length / 2 : length), MSG_NOSIGNAL);
  }

  static void Send(int connection, const std::string & text) { ::send(connection, text.data(), text.size(), MSG_NOSIGNAL); }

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
  std::string               m_Status;
  int                       m_Listen = -1;
  int                       m_Port = 0;
  std::atomic<int>          m_Requests{ 0 };
  std::atomic<int>          m_Waiting{ 0 };
  std::atomic<int>          m_MostWaiting{ 0 };
  std::atomic<bool>         m_Stop{ false };
  std::vector<std::thread>  m_Answers; ///< touched by the serving thread only, until it is joined
  std::thread               m_Thread;
};

inline std::vector<std::uint8_t>
SidecarBytes(const fs::path & folder)
{
  WriteSidecar(folder / "x.tfad");
  std::ifstream in(folder / "x.tfad", std::ios::binary);
  return { std::istreambuf_iterator<char>(in), {} };
}

/** For FaultyServer: one range per request. */
inline tfad::HttpOptions
OneRangeOptions()
{
  tfad::HttpOptions options = ExactOptions();
  options.rangesPerRequest = 1;
  return options;
}
} // namespace tfad::test

#endif
