#include "tfadAdaptiveDecompressionImageFilter.h"
#include "tfadCommands.h"
#include "tfadLodOptions.h"
#include "tfadItkImageAdapters.h"
#include "tfadTFADImageIO.h"
#include "tfadProgressBar.h"
#include "tfadRayCastImageFilter.h"
#include "tfadImageFiles.h"
#include "tfadScene.h"
#include "tfadVolumeInput.h"

#include <itkCommand.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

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
  double              azimuth = 0, elevation = 0, roll = 0, zoom = 1, viewAngle = 30, step = 0.5;
  double              earlyTermination = 0.995;
  std::string         projection = "orthographic";
  std::size_t         width = 512, height = 512;
  std::vector<double> background;
  std::string         preIntegration, shading, emptySpaceSkipping; // "on" / "off", empty = scene's
  LodOptions          lod;
  unsigned            threads = 0;
};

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
  if (given("--azimuth"))
    scene.camera.azimuth = args.azimuth;
  if (given("--elevation"))
    scene.camera.elevation = args.elevation;
  if (given("--roll"))
    scene.camera.roll = args.roll;
  if (given("--zoom"))
    scene.camera.zoom = args.zoom;
  if (given("--view-angle"))
    scene.camera.viewAngle = args.viewAngle;
  if (given("--projection"))
    scene.camera.projection =
      args.projection == "perspective" ? Camera::Projection::Perspective : Camera::Projection::Orthographic;
  if (given("--width"))
    scene.settings.width = args.width;
  if (given("--height"))
    scene.settings.height = args.height;
  if (given("--step"))
    scene.settings.step = args.step;
  if (given("--early-termination"))
    scene.settings.earlyTermination = args.earlyTermination;
  if (!args.preIntegration.empty())
    scene.settings.preIntegration = OnOff(args.preIntegration);
  if (!args.shading.empty())
    scene.settings.shading = OnOff(args.shading);
  if (!args.emptySpaceSkipping.empty())
    scene.settings.emptySpaceSkipping = OnOff(args.emptySpaceSkipping);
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
  return scene;
}

void
RunRender(const RenderArguments & args, const CLI::App & command)
{
  const Scene    scene = ComposeScene(args, command);
  const unsigned threads = UseThreads(args.threads);
  InputVolume input;
  Camera      camera;
  if (TFADImageIO::New()->CanReadFile(scene.volume.c_str()))
  {
    // A sidecar: the TF and the viewpoint choose what to decode.
    const auto reader = std::make_shared<const SidecarReader>(scene.volume);
    camera = scene.camera.Resolve(reader->Header().geometry);
    auto decoder = AdaptiveDecompressionImageFilter::New();
    decoder->SetSidecar(reader);
    decoder->SetTransferFunction(*scene.transferFunction);
    decoder->SetLodSettings(scene.lod);
    decoder->SetViewDirection(ToItkVector(camera.ViewDirection()));
    decoder->SetRenderStep(scene.settings.step);
    decoder->Update();
    PrintSelection(std::cout, decoder->GetOutcome(), scene.lod, reader->Grid().BlockCount());
    std::cout << "  decoding  " << decoder->GetDecodeMilliseconds() << " ms\n";
    input.image = decoder->GetOutput();
    input.encoding = reader->Header().encoding;
  }
  else
  {
    ProgressBar progress("reading " + scene.volume);
    input = ReadInputVolume(scene.volume, args.series, progress.Callback());
    camera = scene.camera.Resolve(GeometryOf(*input.image));
  }
  for (const std::string & warning : input.warnings)
  {
    std::cerr << "warning: " << warning << '\n';
  }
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
  filter->SetNumberOfWorkUnits(threads);
  ProgressBar progress("rendering");
  auto        observer = itk::CStyleCommand::New();
  observer->SetClientData(&progress);
  observer->SetCallback([](itk::Object * caller, const itk::EventObject &, void * data) {
    static_cast<ProgressBar *>(data)->Update(static_cast<itk::ProcessObject *>(caller)->GetProgress());
  });
  filter->AddObserver(itk::ProgressEvent(), observer);
  const auto start = std::chrono::steady_clock::now();
  filter->Update();
  const double milliseconds =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  RgbaImage     image(scene.settings.width, scene.settings.height);
  const float * rgba = reinterpret_cast<const float *>(filter->GetOutput()->GetBufferPointer());
  image.pixels.assign(rgba, rgba + image.width * image.height * 4);
  WriteExr(image, args.output);
  const std::string png =
    args.png.empty() ? std::filesystem::path(args.output).replace_extension(".png").string() : args.png;
  WritePng(image, scene.background, png);
  std::cout << "rendered " << image.width << "x" << image.height << " in " << milliseconds << " ms ("
            << threads << " threads, step " << scene.settings.step << " mm, pre-integration "
            << (scene.settings.preIntegration ? "on" : "off") << ", shading " << (scene.settings.shading ? "on" : "off")
            << ")\nwrote " << args.output << " and " << png << '\n';
}
} // namespace

void
RegisterRenderCommand(CLI::App & app)
{
  auto   args = std::make_shared<RenderArguments>();
  auto * command = app.add_subcommand("render", "Render a volume with a transfer function (OpenEXR and PNG)");
  command->add_option("input", args->input, "DICOM folder or file, image file, or .tfad (default: the scene's volume)");
  command->add_option("--scene", args->scene, "Scene file (docs/SceneFormat.md); flags override it");
  command->add_option("--tf", args->transferFunction, "Transfer function: JSON, or presets.xml:NAME (3D Slicer)");
  command->add_option("-o,--output", args->output, "OpenEXR image to write (float RGBA, linear)")->required();
  command->add_option("--png", args->png, "PNG to write beside it (default: the output with .png)");
  command->add_option("--series", args->series.series, "SeriesInstanceUID to read");
  command->add_option("--azimuth", args->azimuth, "Degrees about the head-foot axis (0: from the front)");
  command->add_option("--elevation", args->elevation, "Degrees towards the head");
  command->add_option("--roll", args->roll, "Degrees about the view direction");
  command->add_option("--zoom", args->zoom, "1 fits the volume")->check(CLI::PositiveNumber);
  command->add_option("--projection", args->projection, "orthographic or perspective")
    ->check(CLI::IsMember({ "orthographic", "perspective" }));
  command->add_option("--view-angle", args->viewAngle, "Perspective field of view, degrees")->check(CLI::Range(1.0, 170.0));
  command->add_option("--width", args->width, "Image width")->check(CLI::Range(1, 16384));
  command->add_option("--height", args->height, "Image height")->check(CLI::Range(1, 16384));
  command->add_option("--step", args->step, "Sampling step in mm")->check(CLI::PositiveNumber);
  command->add_option("--background", args->background, "Background r,g,b (linear, 0..1)")->delimiter(',')->expected(3);
  command->add_option("--pre-integration", args->preIntegration, "on (default) or off")->check(CLI::IsMember({ "on", "off" }));
  command->add_option("--shading", args->shading, "on or off (default)")->check(CLI::IsMember({ "on", "off" }));
  command->add_option("--early-termination", args->earlyTermination, "Opacity at which rays stop (1 = never)")
    ->check(CLI::Range(0.5, 1.0));
  command->add_option("--empty-space-skipping", args->emptySpaceSkipping, "on (default) or off")
    ->check(CLI::IsMember({ "on", "off" }));
  args->lod.Add(*command);
  AddThreadsOption(*command, args->threads);
  command->callback([args, command] { RunRender(*args, *command); });
}

} // namespace tfad::cli
