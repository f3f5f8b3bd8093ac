#include "tfadAdaptiveDecompressionImageFilter.h"
#include "tfadCommands.h"
#include "tfadTransferOutput.h"
#include "tfadLodOptions.h"
#include "tfadViewOptions.h"
#include "tfadItkImageAdapters.h"
#include "tfadTFADImageIO.h"
#include "tfadProgressBar.h"
#include "tfadReadableText.h"
#include "tfadRayCastImageFilter.h"
#include "tfadImageFiles.h"
#include "tfadScene.h"
#include "tfadSelectionDecoding.h"
#include "tfadSidecarLocation.h"
#include "tfadVirtuallyLosslessSearch.h"
#include "tfadVolumeInput.h"
#include "tfadVolumeRenderer.h"

#include <itkCommand.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace tfad::cli
{
namespace
{
struct RenderArguments
{
  std::string         input;
  std::string         scene;
  std::string         transferFunction;
  std::string         output;
  std::string         png;
  SeriesOptions       series;
  ViewOptions         view;
  double              step = RenderSettings{}.step;
  double              earlyTermination = RenderSettings{}.earlyTermination;
  std::vector<double> background;
  std::string         preIntegration, shading, emptySpaceSkipping; // "on" / "off", empty = scene's
  std::string         compositing;                                 // empty = scene's, else the TF's
  std::string         sampling;                                    // "adaptive" / "fixed", empty = scene's
  LodOptions          lod;
  // For .tfad input: each block sampled at its own level (interblock), or decoded back to 16^3 (expand).
  std::string         interpolation = "interblock";
  bool                force = false;
  unsigned            threads = 0;
  unsigned            packetLanes = 0; // 0: the widest the CPU has
};

/** The images a render writes: chosen by -o's extension before anything is rendered. */
struct RenderOutputs
{
  std::string exr; ///< empty: none
  std::string png;
};

std::string
LowerExtension(const std::string & path)
{
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  return extension;
}

/** -o x.exr: OpenEXR, with a PNG beside it (or at --png); -o x.png: the PNG alone. */
RenderOutputs
PlanOutputs(const RenderArguments & args)
{
  const std::string extension = LowerExtension(args.output);
  if (extension != ".exr" && extension != ".png")
  {
    throw std::runtime_error(args.output + ": unknown image format '" + extension + "' (use .exr, or .png for a PNG alone)");
  }
  if (!args.png.empty() && LowerExtension(args.png) != ".png")
  {
    throw std::runtime_error(args.png + ": --png needs a .png file name");
  }
  RenderOutputs outputs{ args.output, args.png.empty() ? std::filesystem::path(args.output).replace_extension(".png").string()
                                                      : args.png };
  if (extension == ".png")
  {
    if (!args.png.empty())
    {
      throw std::runtime_error(args.png + ": --png goes with an .exr output; -o " + args.output + " is the PNG already");
    }
    outputs = { "", args.output };
  }
  for (const std::string & path : { outputs.exr, outputs.png })
  {
    if (!path.empty())
    {
      RequireFileOutput(path, args.force);
    }
  }
  return outputs;
}

/** Both images written before either appears: a failure leaves neither. */
void
WriteOutputs(const RgbaImage & image, const std::array<double, 3> & background, const RenderOutputs & outputs)
{
  std::optional<AtomicFile> exr;
  if (!outputs.exr.empty())
  {
    exr.emplace(outputs.exr);
    WriteExr(image, *exr);
  }
  AtomicFile png(outputs.png);
  WritePng(image, background, png);
  if (exr)
  {
    exr->Commit();
  }
  png.Commit();
}

bool
OnOff(const std::string & value)
{
  return value == "on";
}

/** The scene file, then every flag that was given on top of it. */
Scene
ComposeScene(const RenderArguments & args, const CLI::App & command)
{
  Scene      scene = args.scene.empty() ? Scene{} : Scene::Load(args.scene);
  const auto given = [&](const char * option) { return command.get_option(option)->count() > 0; };
  if (!args.input.empty())
    scene.volume = args.input;
  if (!args.transferFunction.empty())
  {
    scene.transferFunctionPath = args.transferFunction;
    scene.transferFunction.reset();
  }
  args.view.Override(scene.camera, scene.settings.width, scene.settings.height, command);
  if (given("--step"))
    scene.settings.step = args.step;
  if (given("--early-termination"))
    scene.settings.earlyTermination = args.earlyTermination;
  if (!args.preIntegration.empty())
    scene.settings.preIntegration = OnOff(args.preIntegration);
  if (!args.shading.empty())
  {
    scene.settings.shading = OnOff(args.shading);
    scene.shadingGiven = true;
  }
  if (!args.compositing.empty())
  {
    scene.settings.compositing = ParseCompositing(args.compositing);
    scene.compositingGiven = true;
  }
  if (!args.emptySpaceSkipping.empty())
    scene.settings.emptySpaceSkipping = OnOff(args.emptySpaceSkipping);
  if (!args.sampling.empty())
    scene.settings.adaptiveSampling = args.sampling == "adaptive";
  scene.settings.packetLanes = args.packetLanes;
  if (!args.background.empty())
    scene.background = { args.background[0], args.background[1], args.background[2] };
  args.lod.Override(scene.lod, command);
  if (scene.volume.empty())
  {
    throw std::runtime_error("no volume: give INPUT or a scene with \"volume\"");
  }
  if (!scene.transferFunction)
  {
    if (scene.transferFunctionPath.empty())
    {
      throw std::runtime_error("no transfer function: give --tf or a scene with \"transferFunction\"");
    }
    scene.transferFunction = TransferFunction::Load(scene.transferFunctionPath);
  }
  scene.ApplyTransferFunctionAppearance();
  scene.Validate();
  return scene;
}

/** "off", "on", "on (ambient 0.1, diffuse 0.9, specular 0.2, power 10)" for a preset's coefficients,
 *  or what a projection does instead. */
std::string
ShadingText(const Scene & scene)
{
  if (scene.settings.compositing != Compositing::Emission)
  {
    return "none (" + CompositingName(scene.settings.compositing) + ": the TF at the ray's extreme value)";
  }
  if (!scene.settings.shading)
  {
    return "off";
  }
  const Lighting & l = scene.settings.lighting;
  if (l == Lighting{})
  {
    return "on";
  }
  std::ostringstream text;
  text << "on (ambient " << l.ambient << ", diffuse " << l.diffuse << ", specular " << l.specular << ", power "
       << l.specularPower << ")";
  return text.str();
}

double
MillisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void
PrintResident(std::size_t bytes, const ImageGeometry & geometry)
{
  std::cout << "  resident  " << bytes << " bytes of volume (" << std::fixed << std::setprecision(1)
            << 100.0 * double(bytes) / (2.0 * double(geometry.VoxelCount())) << "% of the full volume's)\n"
            << std::defaultfloat << std::setprecision(6);
}

/** The filter's progress events on `bar` (which must outlive the filter's updates). */
void
ShowProgress(itk::ProcessObject & filter, ProgressBar & bar)
{
  auto observer = itk::CStyleCommand::New();
  observer->SetClientData(&bar);
  observer->SetCallback([](itk::Object * caller, const itk::EventObject &, void * data) {
    static_cast<ProgressBar *>(data)->Update(static_cast<itk::ProcessObject *>(caller)->GetProgress());
  });
  filter.AddObserver(itk::ProgressEvent(), observer);
}

/** The samples the rays took; with adaptive sampling, by the level of the blocks they lie in. */
void
PrintSamples(std::ostream & out, const RayCaster & caster, bool adaptive)
{
  const std::uint64_t total = caster.Samples();
  out << "  samples   " << total;
  if (adaptive && total > 0)
  {
    const RayCaster::SpacingCounts counts = caster.SamplesBySpacing();
    const char *                   levels[] = { "L16", "L8", "L4", "L2", "L1 or discarded" };
    const char *                   separator = " (";
    for (std::size_t n = 0; n < counts.size(); ++n)
    {
      out << separator << levels[n] << " " << std::fixed << std::setprecision(1) << 100.0 * double(counts[n]) / double(total)
          << "%" << std::defaultfloat << std::setprecision(6);
      separator = ", ";
    }
    out << ")";
  }
  out << "\n";
}

/** A sidecar rendered from its blocks at their own levels: select, decode the samples, ray cast. */
RgbaImage
RenderMultiresolution(const SidecarReader & reader, const Scene & scene, const Camera & camera, double & milliseconds)
{
  const ImageGeometry &  geometry = reader.Header().geometry;
  LodSelector            selector(reader);
  SelectionRequest request = MakeSelectionRequest(scene.lod, *scene.transferFunction, camera.ViewDirection(),
                                                  scene.settings.step, scene.settings.compositing);
  request.frame = ViewFrame{ camera, scene.settings.width, scene.settings.height }; // blocks off the image are not read
  SelectionOutcome       outcome;
  if (scene.lod.scheme == LodScheme::VirtuallyLossless)
  {
    // With a camera, virtually lossless is verified: HQ at the highest ratio whose render stays within the limits.
    VirtuallyLosslessResult found;
    {
      ProgressBar progress("searching for virtually lossless");
      found = SearchVirtuallyLossless(reader, selector, request, camera, scene.settings, scene.background, {},
                                      progress.Callback());
    }
    outcome = found.outcome;
    std::cout << "  search    " << CountText(found.probes, "render") << " in " << DurationText(found.milliseconds / 1000)
              << ": " << std::fixed << std::setprecision(2) << outcome.achievedRatio << ":1 (HQ's target "
              << found.ratio << ":1) renders within dE_RMS " << std::setprecision(4) << found.probe.rmsDeltaE
              << ", max dE " << found.probe.maxDeltaE << " of the full render\n"
              << std::defaultfloat << std::setprecision(6);
  }
  else
  {
    outcome = selector.Select(request);
  }
  PrintSelection(std::cout, outcome, scene.lod, reader.Grid().BlockCount());
  MultiresolutionVolume volume;
  const auto            start = std::chrono::steady_clock::now();
  {
    ProgressBar progress("decoding");
    UpdateMultiresolutionVolume(reader, outcome.selection, volume, progress.Callback());
  }
  std::cout << "  decoding  " << DurationText(MillisecondsSince(start) / 1000) << "\n";
  PrintTransfer(std::cout, reader);
  PrintResident(volume.MemoryBytes(), geometry);
  const VolumeRenderer renderer(volume, geometry, *scene.transferFunction, reader.Header().encoding, scene.settings);
  ProgressBar          progress("rendering");
  const auto           renderStart = std::chrono::steady_clock::now();
  RgbaImage            image = renderer.Render(camera, progress.Callback());
  milliseconds = MillisecondsSince(renderStart);
  PrintSamples(std::cout, renderer.Caster(), scene.settings.adaptiveSampling);
  return image;
}

/** An ITK image of stored values through RayCastImageFilter. */
RgbaImage
RenderImage(const InputVolume & input, const Scene & scene, const Camera & camera, unsigned threads,
            double & milliseconds)
{
  auto filter = RayCastImageFilter::New();
  filter->SetInput(input.image);
  filter->SetTransferFunction(*scene.transferFunction);
  filter->SetEncoding(input.encoding);
  filter->SetCamera(camera);
  filter->SetSize({ { scene.settings.width, scene.settings.height } });
  filter->SetStep(scene.settings.step);
  filter->SetPreIntegration(scene.settings.preIntegration);
  filter->SetEarlyTermination(scene.settings.earlyTermination);
  filter->SetEmptySpaceSkipping(scene.settings.emptySpaceSkipping);
  filter->SetShading(scene.settings.shading);
  filter->SetLighting(scene.settings.lighting);
  filter->SetCompositing(scene.settings.compositing);
  filter->SetPacketLanes(scene.settings.packetLanes);
  filter->SetNumberOfWorkUnits(threads);
  ProgressBar progress("rendering");
  ShowProgress(*filter, progress);
  const auto start = std::chrono::steady_clock::now();
  filter->Update();
  milliseconds = MillisecondsSince(start);
  RgbaImage     image(scene.settings.width, scene.settings.height);
  const float * rgba = reinterpret_cast<const float *>(filter->GetOutput()->GetBufferPointer());
  image.pixels.assign(rgba, rgba + image.width * image.height * 4);
  return image;
}
void
RunRender(const RenderArguments & args, const CLI::App & command)
{
  const RenderOutputs outputs = PlanOutputs(args);
  const Scene    scene = ComposeScene(args, command);
  const unsigned threads = UseThreads(args.threads);
  InputVolume input;
  Camera      camera;
  RgbaImage   image;
  double      milliseconds = 0;
  const bool sidecar = TFADImageIO::New()->CanReadFile(scene.volume.c_str());
  // The default is what TFAD is for, a fraction of the data; a user who expects every voxel is told.
  const auto noteDefaultScheme = [&] {
    if (args.scene.empty() && command.get_option("--scheme")->count() == 0)
    {
      std::cerr << "note: no --scheme: rendering " << LodSchemeName(scene.lod.scheme) << " at " << scene.lod.ratio
                << ":1, which is lossy (--scheme full reads every block)\n";
    }
  };
  if (sidecar && args.interpolation == "interblock")
  {
    const SidecarReader reader(OpenSidecarSource(scene.volume));
    noteDefaultScheme();
    camera = scene.camera.Resolve(reader.Header().geometry);
    image = RenderMultiresolution(reader, scene, camera, milliseconds);
  }
  else if (sidecar)
  {
    // Expanded: every selected block decoded back to 16^3 into a full-resolution volume.
    const auto reader = std::make_shared<const SidecarReader>(OpenSidecarSource(scene.volume));
    noteDefaultScheme();
    camera = scene.camera.Resolve(reader->Header().geometry);
    auto decoder = AdaptiveDecompressionImageFilter::New();
    decoder->SetSidecar(reader);
    decoder->SetTransferFunction(*scene.transferFunction);
    decoder->SetLodSettings(scene.lod);
    decoder->SetViewDirection(ToItkVector(camera.ViewDirection()));
    decoder->SetRenderStep(scene.settings.step);
    decoder->SetCompositing(scene.settings.compositing);
    decoder->SetVerificationRender(camera, scene.settings, scene.background); // for virtually lossless
    {
      ProgressBar progress("decoding");
      ShowProgress(*decoder, progress);
      decoder->Update();
      decoder->RemoveAllObservers();
    }
    PrintSelection(std::cout, decoder->GetOutcome(), scene.lod, reader->Grid().BlockCount());
    std::cout << "  decoding  " << DurationText(decoder->GetDecodeMilliseconds() / 1000) << "\n";
    PrintTransfer(std::cout, *reader);
    PrintResident(2 * reader->Header().geometry.VoxelCount(), reader->Header().geometry);
    input.image = decoder->GetOutput();
    input.encoding = reader->Header().encoding;
  }
  else
  {
    ProgressBar progress("reading " + RedactedLocation(scene.volume));
    input = ReadInputVolume(scene.volume, args.series, progress.Callback());
    if (const std::string lod = args.lod.Given(command); !lod.empty())
    {
      input.warnings.insert(input.warnings.begin(), lod + ": for .tfad input only; " + scene.volume +
                                                      " is not a sidecar and is rendered from all its voxels (tfad "
                                                      "compress makes one)");
    }
    camera = scene.camera.Resolve(GeometryOf(*input.image));
  }
  for (const std::string & warning : input.warnings)
  {
    std::cerr << "warning: " << warning << '\n';
  }
  if (input.image)
  {
    image = RenderImage(input, scene, camera, threads, milliseconds);
  }
  WriteOutputs(image, scene.background, outputs);
  std::cout << "rendered " << image.width << "x" << image.height << " in " << DurationText(milliseconds / 1000) << " ("
            << CountText(threads, "thread") << ", step " << scene.settings.step << " mm, pre-integration "
            << (scene.settings.preIntegration ? "on" : "off") << ", shading " << ShadingText(scene)
            << ", sampling " << (scene.settings.adaptiveSampling ? "adaptive" : "fixed") << ")\nwrote "
            << (outputs.exr.empty() ? outputs.png : outputs.exr + " and " + outputs.png) << '\n';
}

} // namespace

void
RegisterRenderCommand(CLI::App & app)
{
  auto   args = std::make_shared<RenderArguments>();
  auto * command = app.add_subcommand("render", "Render a volume with a transfer function (OpenEXR and PNG)");
  command->add_option("input", args->input, "DICOM folder or file, image file, or .tfad (default: the scene's volume)");
  command->add_option("--scene", args->scene, "Scene file (docs/SceneFormat.md); flags override it (default: none)");
  command->add_option("--tf", args->transferFunction, "Transfer function: JSON, or presets.xml:NAME (3D Slicer; default: the scene's)");
  command->add_option("-o,--output", args->output,
                      "Image to write: .exr (float RGBA, linear; a PNG is written beside it) or .png (that alone)")
    ->required();
  command->add_option("--png", args->png, "Where the PNG beside an .exr goes (default: the output with .png)");
  command->add_option("--series", args->series.series, "SeriesInstanceUID to read (default: the most slices)");
  args->view.Add(*command);
  command->add_option("--step", args->step, "Sampling step in mm")->check(PositiveNumber());
  command->add_option("--background", args->background, "Background r,g,b (linear, 0..1; default: the scene's, else black)")
    ->delimiter(',')
    ->expected(3)
    ->check(FiniteNumber());
  command->add_option("--pre-integration", args->preIntegration, "on or off (default: the scene's, else on)")
    ->check(CLI::IsMember({ "on", "off" }));
  command->add_option("--shading", args->shading,
                      "on or off (default: the scene's, else the TF's (a Slicer preset's shade), else off)")->check(CLI::IsMember({ "on", "off" }));
  command->add_option("--compositing", args->compositing,
                      "composite, mip or minip (default: the scene's, else mip for a Slicer *-MIP preset, else composite)")
    ->check(CLI::IsMember(CompositingNames()));
  command->add_option("--early-termination", args->earlyTermination, "Opacity at which rays stop (1 = never)")
    ->check(CLI::Range(0.5, 1.0));
  command->add_option("--empty-space-skipping", args->emptySpaceSkipping, "on or off (default: the scene's, else on)")
    ->check(CLI::IsMember({ "on", "off" }));
  args->lod.Add(*command);
  AddForceOption(*command, args->force);
  command->add_option("--sampling", args->sampling,
                      "With --interpolation interblock: fixed (every --step; default: the scene's, else fixed) or adaptive (each block at its "
                      "own sample spacing: faster, coarser)")
    ->check(CLI::IsMember({ "adaptive", "fixed" }));
  command->add_option("--interpolation", args->interpolation,
                      "For .tfad input: interblock (each block held and sampled at its own level) or expand (every block decoded back to 16^3)")
    ->check(CLI::IsMember({ "interblock", "expand" }))
    ->capture_default_str();
  command->add_option("--packet-lanes", args->packetLanes,
                      "Rays per packet: 16 (AVX-512) or 8 (AVX2); default: the widest the CPU has")
    ->check(CLI::IsMember({ 8u, 16u }));
  AddThreadsOption(*command, args->threads);
  command->callback([args, command] { RunRender(*args, *command); });
}

} // namespace tfad::cli
