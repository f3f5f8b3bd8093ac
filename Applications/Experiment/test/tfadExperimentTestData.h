#ifndef tfadExperimentTestData_h
#define tfadExperimentTestData_h

#include "tfadExperiment.h"
#include "tfadPhantomSeriesWriter.h"
#include "tfadSidecarWriter.h"

#include <filesystem>
#include <string>

namespace tfad::test
{
/** A small abdomen phantom as a lossless sidecar, and the experiment's settings for it. */
inline std::string
SmallAbdomen(const std::filesystem::path & folder)
{
  const tfad::Phantom        phantom = tfad::Phantom::Create("abdomen", 3);
  tfad::PhantomSeriesOptions options;
  options.size = { 128, 128, 96 };
  const tfad::PhantomScan scan(phantom, options);
  tfad::VolumeDescription volume;
  volume.geometry = scan.VolumeGeometry();
  volume.encoding = scan.Encoding();
  tfad::CompressionOptions compression;
  const std::string path = (folder / "abdomen.tfad").string();
  tfad::CompressVolume(scan.RenderVolume().data(), volume, compression, path);
  return path;
}

inline tfad::ExperimentSettings
QuickSettings()
{
  tfad::ExperimentSettings settings;
  settings.name = "abdomen 128";
  settings.ratios = { 6, 10 };
  settings.panelRatio = 10;
  settings.transferFunction =
    tfad::TransferFunction::Load(std::string(TFAD_SOURCE_DIR) + "/ExampleData/TransferFunctions/abdomen.json");
  settings.camera.azimuth = 30;
  settings.camera.elevation = 15;
  settings.camera.zoom = 1.5;
  settings.render.width = settings.render.height = 128;
  settings.render.step = 1;
  settings.sweepSteps = { 1, 2 };
  settings.repeats = 1;
  return settings;
}
} // namespace tfad::test

#endif
