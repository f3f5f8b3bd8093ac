#include "tfadAtomicFile.h"
#include "tfadCommands.h"
#include "tfadSceneValidation.h"
#include "tfadExperimentReport.h"
#include "tfadPaperTables.h"
#include "tfadPhantomSeriesWriter.h"
#include "tfadProgressBar.h"
#include "tfadReadableText.h"
#include "tfadSidecarWriter.h"
#include "tfadSvgPlot.h"
#include "tfadTFADImageIO.h"
#include "tfadVolumeInput.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

namespace tfad::cli
{
namespace
{
namespace fs = std::filesystem;

struct ExperimentArguments
{
  std::string              input;
  std::string              phantom;
  std::string              transferFunction;
  std::string              output;
  std::vector<double>      ratios;
  std::vector<std::string> schemes;
  double                   azimuth = 30, elevation = 15, zoom = 1.3, step = RenderSettings{}.step;
  std::size_t              size = 512;
  std::string              occlusion = "auto";
  std::string              realCt; ///< where --paper finds the real CT series; empty: they are left out
  unsigned                 repeats = ExperimentSettings{}.repeats;
  unsigned                 mostRepeats = 0;
  bool                     noOcclusionGain = false;
  bool                     noSweep = false, paper = false, quick = false, force = false;
  SeriesOptions            series;
  unsigned                 threads = 0;
};

/** The example TF of a phantom, from the source tree this tool was built from. */
std::string
ExampleTransferFunction(const std::string & phantom)
{
  return std::string(TFAD_EXAMPLE_DATA_DIR) + "/TransferFunctions/" + phantom + ".json";
}

/** Writes a phantom (the paper's size, or a quarter of it for --quick) as a lossless sidecar. */
std::string
PhantomSidecar(const std::string & name, bool quick, const fs::path & folder)
{
  const Phantom        phantom = Phantom::Create(name, 1);
  PhantomSeriesOptions options;
  if (quick)
  {
    for (std::size_t a = 0; a < 3; ++a)
    {
      options.size[a] = phantom.DefaultSize()[a] / 4;
    }
  }
  ProgressBar scanning("scanning the " + name + " phantom");
  options.progress = scanning.Callback();
  const PhantomScan               scan(phantom, options);
  const std::vector<std::int16_t> voxels = scan.RenderVolume();
  VolumeDescription               volume;
  volume.geometry = scan.VolumeGeometry();
  volume.encoding = scan.Encoding();
  CompressionOptions compression;
  const std::string path = (folder / (name + ".tfad")).string();
  ProgressBar       progress("compressing");
  compression.progress = progress.Callback();
  CompressVolume(voxels.data(), volume, compression, path);
  return path;
}

/** A DICOM folder or image file compressed losslessly into `folder`. */
std::string
CompressedInput(const std::string & source, const SeriesOptions & series, const fs::path & folder)
{
  InputVolume input;
  {
    ProgressBar progress("reading " + source);
    input = ReadInputVolume(source, series, progress.Callback());
  }
  for (const std::string & warning : input.warnings)
  {
    std::cerr << "warning: " << warning << '\n';
  }
  const VolumeDescription volume = DescribeInput(input);
  CompressionOptions options;
  const std::string path = (folder / "volume.tfad").string();
  ProgressBar       progress("compressing");
  options.progress = progress.Callback();
  CompressVolume(input.image->GetBufferPointer(), volume, options, path);
  return path;
}

/** The sidecar the experiment runs on: the input itself, or the input compressed into the report folder. */
std::string
SidecarFor(const ExperimentArguments & args, const fs::path & folder)
{
  if (!args.phantom.empty())
  {
    return PhantomSidecar(args.phantom, args.quick, folder);
  }
  if (TFADImageIO::New()->CanReadFile(args.input.c_str()))
  {
    return args.input;
  }
  return CompressedInput(args.input, args.series, folder);
}

/** Runs one experiment into `folder` and writes its CSV and report. */
ExperimentResult
RunInto(const std::string & sidecar, ExperimentSettings settings, const fs::path & folder)
{
  ProgressBar progress("experiment " + settings.name);
  settings.progress = progress.Callback();
  ExperimentResult result = RunExperiment(sidecar, settings, folder.string());
  WriteResultsCsv(result, (folder / "results.csv").string());
  WriteReportHtml(result, (folder / "index.html").string());
  return result;
}

void
ApplyArguments(const ExperimentArguments & args, const CLI::App & command, ExperimentSettings & settings)
{
  const auto given = [&](const char * option) { return command.get_option(option)->count() > 0; };
  if (!args.ratios.empty())
  {
    settings.ratios = args.ratios;
  }
  if (!args.schemes.empty())
  {
    settings.schemes = args.schemes;
  }
  if (given("--azimuth") || !args.paper)
  {
    settings.camera.azimuth = args.azimuth;
  }
  if (given("--elevation") || !args.paper)
  {
    settings.camera.elevation = args.elevation;
  }
  if (given("--zoom") || !args.paper)
  {
    settings.camera.zoom = args.zoom;
  }
  settings.render.step = args.step;
  settings.render.width = settings.render.height = args.quick ? std::min<std::size_t>(args.size, 256) : args.size;
  ApplyTransferFunctionAppearance(settings.transferFunction, settings.render, false, false); // as tfad render would
  settings.occlusion = ParseOcclusionMode(args.occlusion);
  settings.renderSweep = !args.noSweep;
  settings.repeats = args.repeats;
  settings.mostRepeats = args.mostRepeats;
  settings.occlusionGain = !args.noOcclusionGain;
  ValidateCamera(settings.camera);
  ValidateRenderSettings(settings.render);
  for (const double ratio : settings.ratios)
  {
    LodSettings lod;
    lod.ratio = ratio;
    ValidateLodSettings(lod);
  }
}

void
RunPaper(const ExperimentArguments & args, const CLI::App & command, const fs::path & folder)
{
  const auto                    start = std::chrono::steady_clock::now();
  std::vector<ExperimentResult> results;
  for (const char * name : { "heart", "chest", "abdomen" })
  {
    const fs::path sub = folder / name;
    fs::create_directories(sub);
    ExperimentSettings settings = PaperSettings(name, TransferFunction::Load(ExampleTransferFunction(name)));
    ApplyArguments(args, command, settings);
    const std::string sidecar = PhantomSidecar(name, args.quick, sub);
    results.push_back(RunInto(sidecar, settings, sub));
    fs::remove(sidecar);
    PrintHeadline(results.back(), std::cout);
  }
  // The shared real CT series too, with a TF for their anatomy, when they are there.
  std::vector<std::string> realCt;
  if (args.realCt.empty())
  {
    std::cerr << "note: no --real-ct DIR: the real CT series (philips-s2010, philips-tilt-s3010) are left out\n";
  }
  for (const std::string & series : args.realCt.empty() ? std::vector<std::string>{} : RealCtSeries())
  {
    const fs::path dicom = fs::path(args.realCt) / series;
    if (!fs::is_directory(dicom))
    {
      std::cerr << "warning: " << dicom.string() << " not found: the real CT series is left out (--real-ct DIR)\n";
      continue;
    }
    const fs::path sub = folder / series;
    fs::create_directories(sub);
    ExperimentSettings settings = RealCtSettings(series, TransferFunction::Load(ExampleTransferFunction("ct-soft-tissue-bone")));
    ApplyArguments(args, command, settings);
    const std::string sidecar = CompressedInput(dicom.string(), {}, sub);
    PrintHeadline(RunInto(sidecar, settings, sub), std::cout);
    fs::remove(sidecar);
    realCt.push_back(series);
  }
  std::ostringstream tables;
  PrintPaperTables(results[0], results[1], results[2], tables);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  tables << "\n" << (args.quick ? "quick (phantoms at a quarter of the paper's size), " : "") << "ran in "
         << DurationText(seconds) << "\n";
  std::ofstream(folder / "paper-tables.txt") << tables.str();
  std::ofstream index(folder / "index.html");
  index << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>TFAD: the paper's setting</title>"
           "</head><body style=\"font-family:sans-serif\">\n<h1>The paper's setting on the phantoms</h1>\n<ul>\n";
  for (const char * name : { "heart", "chest", "abdomen" })
  {
    index << "<li><a href=\"" << name << "/index.html\">" << name << "</a></li>\n";
  }
  for (const std::string & series : realCt)
  {
    index << "<li><a href=\"" << series << "/index.html\">" << series << "</a> (real CT)</li>\n";
  }
  index << "</ul>\n<pre>" << EscapeXml(tables.str()) << "</pre>\n</body></html>\n";
  std::cout << '\n' << tables.str();
}

/** Moves a finished report into place: the whole folder when the output is new or empty, else
 *  (--force) each of its files over the output's, the output's other files kept. */
void
CommitReport(AtomicFile & report)
{
  std::error_code error;
  if (!fs::is_directory(report.FinalPath(), error) || fs::is_empty(report.FinalPath(), error))
  {
    report.Commit();
    return;
  }
  for (const auto & entry : fs::directory_iterator(report.TemporaryPath()))
  {
    const fs::path target = fs::path(report.FinalPath()) / entry.path().filename();
    fs::remove_all(target);
    fs::rename(entry.path(), target);
  }
}

void
RunExperimentCommand(const ExperimentArguments & args, const CLI::App & command)
{
  UseThreads(args.threads);
  const fs::path folder(args.output);
  if (!args.force)
  {
    RequireNewOrEmptyFolder(args.output, "choose a new one, or --force writes the report into it (replacing the "
                                         "report's own files, keeping the others)");
  }
  // Everything is written beside the output and moved into place when it is complete: a
  // failure leaves no folder, images or half a report behind.
  AtomicFile     report(args.output);
  const fs::path work(report.TemporaryPath());
  if (args.paper || (args.quick && args.input.empty() && args.phantom.empty()))
  {
    fs::create_directories(work);
    RunPaper(args, command, work);
    CommitReport(report);
    std::cout << "report: " << (folder / "index.html").string() << '\n';
    return;
  }
  if (args.input.empty() == args.phantom.empty())
  {
    throw std::runtime_error("give INPUT (.tfad, DICOM folder or image file) or --phantom NAME, not both");
  }
  const std::string tfPath = !args.transferFunction.empty() ? args.transferFunction
                             : !args.phantom.empty()        ? ExampleTransferFunction(args.phantom)
                                                            : std::string();
  if (tfPath.empty())
  {
    throw std::runtime_error("no transfer function: give --tf");
  }
  ExperimentSettings settings;
  settings.transferFunction = TransferFunction::Load(tfPath);
  settings.name = !args.phantom.empty() ? args.phantom : fs::path(args.input).filename().string();
  ApplyArguments(args, command, settings);
  PlanRuns(settings, false); // bad settings fail before any work, and before the folder is made
  fs::create_directories(work);
  const std::string      sidecar = SidecarFor(args, work);
  const ExperimentResult result = RunInto(sidecar, settings, work);
  CommitReport(report);
  PrintHeadline(result, std::cout);
  std::cout << "report: " << (folder / "index.html").string() << " (" << result.runs.size() << " runs; "
            << (folder / "results.csv").string() << ")\n";
}
} // namespace

void
RegisterExperimentCommand(CLI::App & app)
{
  auto   args = std::make_shared<ExperimentArguments>();
  auto * command = app.add_subcommand("experiment", "What accuracy costs: every scheme at every ratio, measured; a report");
  command->add_option("input", args->input, "Lossless .tfad, DICOM folder or image file");
  command->add_option("--phantom", args->phantom, "Run on a built-in phantom instead of INPUT (default: none)")
    ->check(CLI::IsMember(Phantom::Names()));
  command->add_option("--tf", args->transferFunction, "Transfer function (default for a phantom: its example TF)");
  command->add_option("-o,--output", args->output, "Report folder (index.html, results.csv, images)")->required();
  command->add_option("--ratios", args->ratios, "Target ratios (default 4,8,15,30,60)")->delimiter(',');
  command->add_option("--schemes", args->schemes, "Of hq,fast,hq-levels,fast-levels,fast-exact,rece,rece-levels,uni,wq,hq+wq (default all; -levels: without precision "
                      "layers; fast-exact: Fast on unrounded meta-data); full and VL always run")
    ->delimiter(',');
  command->add_option("--azimuth", args->azimuth, "Viewpoint, degrees (as for render)")->check(FiniteNumber());
  command->add_option("--elevation", args->elevation, "Viewpoint, degrees")->check(FiniteNumber());
  command->add_option("--zoom", args->zoom, "1 fits the volume")->check(PositiveNumber());
  command->add_option("--size", args->size, "Image width and height")->check(CLI::Range(16, 4096));
  command->add_option("--step", args->step, "Render step in mm")->check(PositiveNumber());
  command->add_option("--occlusion", args->occlusion, "auto, on or off (HQ and Fast; also rerun without it)")
    ->check(CLI::IsMember(OcclusionModeNames()));
  command->add_option("--repeats", args->repeats, "Timing rounds, each visiting every run once (up to twice as many while a spread exceeds 20%)")
    ->check(CLI::Range(1, 100));
  command->add_option("--most-repeats", args->mostRepeats, "The most timing rounds while a spread exceeds 20% (default: twice --repeats)")
    ->check(CLI::Range(1, 200))
    ->default_str("");
  command->add_flag("--no-sweep", args->noSweep, "Leave out the step-length and pre-integration sweep");
  command->add_flag("--no-occlusion-gain", args->noOcclusionGain, "Leave out HQ and Fast rerun without occlusion");
  command->add_flag("--paper", args->paper,
                    "The paper's setting: heart, chest, abdomen at the paper's sizes, tables 1-4; and the real CT series");
  command->add_option("--real-ct", args->realCt,
                      "The folder where --paper finds philips-s2010 and philips-tilt-s3010 (default: none, left out)");
  command->add_flag("--quick", args->quick, "Phantoms at a quarter of their size, 256x256 images (alone: --paper --quick)");
  command->add_option("--series", args->series.series, "SeriesInstanceUID to read (default: the most slices)");
  command->add_flag("-f,--force", args->force,
                    "Write into a report folder that holds files, replacing the report's own (default: new or empty)");
  AddThreadsOption(*command, args->threads);
  command->callback([args, command] { RunExperimentCommand(*args, *command); });
}

} // namespace tfad::cli
