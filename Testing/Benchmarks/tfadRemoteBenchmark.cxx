// Remote reading over a 100 Mbit/s link (docs/RemoteReading.md): a phantom's DICOM series and
// its .tfad served by a loopback nginx whose limit_rate stands in for the link, one connection
// for every contender. In alternating rounds:
//   remote  tfad's first frame at Fast 15:1 from the URL (open, select, fetch, decode, render),
//           then a viewpoint change (select, fetch what it adds, render); once as nginx serves
//           the file, once without a Content-Type (shorter multipart framing);
//   tfad    downloading the whole .tfad;
//   dicom   downloading the whole series, file after file on one kept-alive connection.
// Prints medians, the ratio of medians and the load average.
//
//   tfadRemoteBenchmark [--phantom abdomen] [--size X Y Z] [--rounds 3] [--rate 12500000] [--work DIR]
//   tfadRemoteBenchmark --series DICOM_DIR --tf TF [--rounds 3] ...   (a real series instead)
#include "tfadCamera.h"
#include "tfadDicomVolumeReader.h"
#include "tfadHttpSource.h"
#include "tfadLodSelector.h"
#include "tfadNginxServer.h"
#include "tfadPhantomSeriesWriter.h"
#include "tfadSelectionDecoding.h"
#include "tfadSidecarWriter.h"
#include "tfadVolumeRenderer.h"

#include <curl/curl.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

namespace
{
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double
SecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double
Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::string
LoadAverage()
{
  std::ifstream in("/proc/loadavg");
  std::string   one, five, fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

std::size_t
Discard(char *, std::size_t size, std::size_t count, void * received)
{
  *static_cast<std::uint64_t *>(received) += size * count;
  return size * count;
}

/** Downloads every URL, one after another on one handle (one kept-alive connection); returns the bytes. */
std::uint64_t
Download(const std::vector<std::string> & urls)
{
  CURL *        curl = curl_easy_init();
  std::uint64_t received = 0;
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, &Discard);
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &received);
  for (const std::string & url : urls)
  {
    curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
    long status = 0;
    if (curl_easy_perform(curl) != CURLE_OK || (curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &status), status != 200))
    {
      std::cerr << "tfadRemoteBenchmark: cannot download " << url << "\n";
      std::exit(1);
    }
  }
  curl_easy_cleanup(curl);
  return received;
}

struct RemoteRound
{
  double        firstFrame = 0, change = 0;              ///< seconds
  std::uint64_t selected = 0, fetched = 0, body = 0;     ///< first frame: selection bytes, file bytes fetched, response bytes
  std::uint64_t changeSelected = 0, changeFetched = 0, changeBody = 0;
  std::uint64_t requests = 0, changeRequests = 0, ranges = 0, changeRanges = 0;
};

RemoteRound
RenderRemote(const std::string & url, const tfad::TransferFunction & tf)
{
  RemoteRound        round;
  const auto         start = Clock::now();
  tfad::HttpOptions  options;
  options.connections = 1; // the link's whole rate: nginx limits each connection
  auto               http = std::make_unique<tfad::HttpSource>(url, options);
  const auto *       source = http.get();
  const tfad::SidecarReader reader(std::move(http));
  const auto &       geometry = reader.Header().geometry;
  tfad::LodSelector  selector(reader);
  tfad::MultiresolutionVolume volume;
  tfad::RenderSettings        settings;
  const auto frame = [&](double azimuth) {
    const tfad::Camera camera = tfad::Camera::Orbit(geometry, azimuth, 0, 0, 1);
    tfad::SelectionRequest request;
    request.scheme = tfad::LodScheme::Fast;
    request.ratio = 15;
    request.transferFunction = tf;
    request.viewDirection = camera.ViewDirection();
    request.renderStep = settings.step;
    const tfad::SelectionOutcome outcome = selector.Select(request);
    tfad::UpdateMultiresolutionVolume(reader, outcome.selection, volume);
    const tfad::VolumeRenderer renderer(volume, geometry, tf, reader.Header().encoding, settings);
    static_cast<void>(renderer.Render(camera));
    return outcome.bytes;
  };
  round.selected = frame(0);
  round.firstFrame = SecondsSince(start);
  const tfad::TransferCounts first = source->Counts();
  round.fetched = first.bytesFetched;
  round.body = first.bodyBytes;
  round.requests = first.requests;
  round.ranges = first.ranges;
  const auto change = Clock::now();
  round.changeSelected = frame(90);
  round.change = SecondsSince(change);
  const tfad::TransferCounts second = source->Counts();
  round.changeFetched = second.bytesFetched - first.bytesFetched;
  round.changeBody = second.bodyBytes - first.bodyBytes;
  round.changeRequests = second.requests - first.requests;
  round.changeRanges = second.ranges - first.ranges;
  return round;
}
} // namespace

int
main(int argc, char ** argv)
{
  std::string                phantomName = "abdomen", rate = "12500000", seriesFolder, tfPath;
  std::array<std::size_t, 3> size{ 0, 0, 0 };
  int                        rounds = 3;
  fs::path                   work = fs::temp_directory_path() / "tfad-remote-benchmark";
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if (arg == "--phantom" && a + 1 < argc)
      phantomName = argv[++a];
    else if (arg == "--size" && a + 3 < argc)
      for (auto & s : size)
        s = std::stoul(argv[++a]);
    else if (arg == "--rounds" && a + 1 < argc)
      rounds = std::stoi(argv[++a]);
    else if (arg == "--rate" && a + 1 < argc)
      rate = argv[++a];
    else if (arg == "--work" && a + 1 < argc)
      work = argv[++a];
    else if (arg == "--series" && a + 1 < argc)
      seriesFolder = argv[++a];
    else if (arg == "--tf" && a + 1 < argc)
      tfPath = argv[++a];
    else
    {
      std::cerr << "usage: tfadRemoteBenchmark [--phantom abdomen | --series DIR --tf TF] [--size X Y Z] [--rounds 3] "
                   "[--rate BYTES_PER_S] [--work DIR]\n";
      return 2;
    }
  }
  if (seriesFolder.empty() != tfPath.empty())
  {
    std::cerr << "tfadRemoteBenchmark: --series and --tf go together\n";
    return 2;
  }
  curl_global_init(CURL_GLOBAL_DEFAULT);
  fs::remove_all(work);
  tfad::test::NginxServer server(work / "nginx", TFAD_NGINX, rate);
  const fs::path          www = server.Root();

  // The series (a phantom's, or the one given, copied) and its .tfad, both served.
  std::string                name = phantomName;
  std::array<std::size_t, 3> voxels{};
  if (seriesFolder.empty())
  {
    const tfad::Phantom        phantom = tfad::Phantom::Create(phantomName, 1);
    tfad::PhantomSeriesOptions options;
    options.size = size;
    voxels = tfad::WritePhantomSeries(phantom, options, (www / "series").string()).size;
    const tfad::PhantomScan scan(phantom, options);
    tfad::VolumeDescription volume;
    volume.geometry = scan.VolumeGeometry();
    volume.encoding = scan.Encoding();
    tfad::CompressVolume(scan.RenderVolume().data(), volume, {}, (www / "volume.tfad").string());
  }
  else
  {
    name = fs::path(seriesFolder).filename().string();
    fs::copy(seriesFolder, www / "series", fs::copy_options::recursive);
    std::vector<std::int16_t> stored;
    const tfad::DicomVolume   dicom = tfad::ReadDicomVolume(seriesFolder, {}, [&](const tfad::ImageGeometry & g) {
      stored.resize(g.VoxelCount());
      return stored.data();
    });
    tfad::VolumeDescription volume;
    volume.geometry = dicom.geometry;
    volume.encoding = dicom.metadata.encoding;
    voxels = dicom.geometry.size;
    tfad::CompressVolume(stored.data(), volume, {}, (www / "volume.tfad").string());
  }
  std::vector<std::string> slices;
  std::uint64_t            seriesBytes = 0;
  for (const auto & entry : fs::recursive_directory_iterator(www / "series"))
  {
    if (!entry.is_regular_file())
    {
      continue;
    }
    slices.push_back(server.Url(fs::relative(entry.path(), www).string(), "slow/"));
    seriesBytes += fs::file_size(entry.path());
  }
  std::sort(slices.begin(), slices.end());
  const std::uint64_t     tfadBytes = fs::file_size(www / "volume.tfad");
  const std::string       url = server.Url("volume.tfad", "slow/");
  const tfad::TransferFunction tf = tfad::TransferFunction::Load(
    tfPath.empty() ? std::string(TFAD_SOURCE_DIR) + "/ExampleData/TransferFunctions/" + phantomName + ".json" : tfPath);

  std::cout << name << " " << voxels[0] << "x" << voxels[1] << "x" << voxels[2] << ": series "
            << seriesBytes << " bytes in " << slices.size() << " files, .tfad " << tfadBytes << " bytes; link "
            << rate << " bytes/s per connection, one connection each\nload average before: " << LoadAverage() << "\n";
  // Two servings of the same file: as nginx types it, and without a type (shorter multipart framing).
  const std::array<std::string, 2> servings{ "slow/", "slow-untyped/" };
  std::array<std::vector<RemoteRound>, 2> remote;
  std::vector<double>                     wholeTfad, wholeSeries;
  for (int r = 0; r < rounds; ++r)
  {
    for (std::size_t s = 0; s < servings.size(); ++s)
    {
      remote[s].push_back(RenderRemote(server.Url("volume.tfad", servings[s]), tf));
    }
    auto start = Clock::now();
    Download({ url });
    wholeTfad.push_back(SecondsSince(start));
    start = Clock::now();
    Download(slices);
    wholeSeries.push_back(SecondsSince(start));
    std::cout << "round " << r + 1 << ": first frame " << remote[0].back().firstFrame << " s (untyped "
              << remote[1].back().firstFrame << " s), viewpoint change " << remote[0].back().change
              << " s, whole .tfad " << wholeTfad.back() << " s, whole series " << wholeSeries.back() << " s\n";
  }
  std::printf("\n");
  std::vector<double> firstFrame, change;
  for (std::size_t s = 0; s < servings.size(); ++s)
  {
    const RemoteRound & last = remote[s].back(); // the bytes are the same every round
    std::printf("/%s Fast 15:1, first frame: selection %llu bytes; fetched %llu file bytes (%+.2f%%), %llu bytes of "
                "responses (%+.2f%%) in %llu ranges, %llu requests\n",
                servings[s].c_str(), (unsigned long long)last.selected, (unsigned long long)last.fetched,
                100.0 * (double(last.fetched) / double(last.selected) - 1), (unsigned long long)last.body,
                100.0 * (double(last.body) / double(last.selected) - 1), (unsigned long long)last.ranges,
                (unsigned long long)last.requests);
    std::printf("/%s viewpoint change (azimuth 0 -> 90): selection %llu bytes; fetched %llu file bytes, %llu bytes of "
                "responses in %llu ranges, %llu requests\n",
                servings[s].c_str(), (unsigned long long)last.changeSelected, (unsigned long long)last.changeFetched,
                (unsigned long long)last.changeBody, (unsigned long long)last.changeRanges,
                (unsigned long long)last.changeRequests);
    std::vector<double> f, c;
    for (const RemoteRound & round : remote[s])
    {
      f.push_back(round.firstFrame);
      c.push_back(round.change);
    }
    std::printf("/%s medians of %d rounds: first frame %.3f s, viewpoint change %.3f s\n", servings[s].c_str(), rounds,
                Median(f), Median(c));
    if (s == 0)
    {
      firstFrame = f;
    }
  }
  const double first = Median(firstFrame), tfadTime = Median(wholeTfad), series = Median(wholeSeries);
  std::printf("whole .tfad %.3f s (%.1fx the first frame from /slow/); whole series %.3f s (%.1fx)\n", tfadTime,
              tfadTime / first, series, series / first);
  // nginx limits each response, not the connection: many small files go faster than the link.
  std::printf("effective rates: whole .tfad %.2f MB/s, whole series %.2f MB/s\n", 1e-6 * double(tfadBytes) / tfadTime,
              1e-6 * double(seriesBytes) / series);
  std::cout << "load average after: " << LoadAverage() << "\n";
  fs::remove_all(work);
  return 0;
}
