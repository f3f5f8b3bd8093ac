// How well the LOD selection serves a maximum (or minimum) intensity projection (docs/Lod.md):
// ΔE_RMS of the interblock projection render at each ratio against the full-quality one, for
// Fast and HQ with the projection's weights, with emission's measure without occlusion, and
// with occlusion (what a projection must not take). A measurement, not a benchmark.
//
//   tfadProjectionSelection X.tfad presets.xml:NAME [mip|minip]
#include "tfadImageDifference.h"
#include "tfadLodSelector.h"
#include "tfadSelectionDecoding.h"
#include "tfadVolumeRenderer.h"

#include <iomanip>
#include <iostream>
#include <tuple>

int
main(int argc, char ** argv)
{
  using namespace tfad;
  if (argc < 3)
  {
    std::cerr << "usage: tfadProjectionSelection X.tfad TF [mip|minip]\n";
    return 2;
  }
  try
  {
    const SidecarReader    reader(argv[1]);
    const TransferFunction tf = TransferFunction::Load(argv[2]);
    const Compositing      projection = ParseCompositing(argc > 3 ? argv[3] : "mip");
    const Camera           camera = Camera::Orbit(reader.Header().geometry, 30, 15, 0, 1.3);
    RenderSettings         settings;
    settings.compositing = projection;
    const auto render = [&](const LevelSelection & selection) {
      MultiresolutionVolume volume;
      UpdateMultiresolutionVolume(reader, selection, volume);
      return VolumeRenderer(volume, reader.Header().geometry, tf, reader.Header().encoding, settings).Render(camera);
    };
    LodSelector      selector(reader);
    SelectionRequest request;
    request.transferFunction = tf;
    request.viewDirection = camera.ViewDirection();
    request.scheme = LodScheme::Full;
    const RgbaImage reference = render(selector.Select(request).selection);
    std::cout << argv[1] << ", " << argv[2] << ", " << CompositingName(projection)
              << ", azimuth 30, elevation 15, zoom 1.3, 512x512: ΔE_RMS against the full-quality render\n"
              << "ratio  fast+weights  fast-emission  fast-occlusion  hq+weights  hq-emission\n"
              << std::fixed << std::setprecision(3);
    for (const double ratio : { 8.0, 15.0, 30.0, 60.0 })
    {
      std::cout << std::setw(5) << ratio;
      for (const auto & [scheme, compositing, occlusion] :
           { std::tuple{ LodScheme::Fast, projection, OcclusionMode::Auto },
             std::tuple{ LodScheme::Fast, Compositing::Emission, OcclusionMode::Off },
             std::tuple{ LodScheme::Fast, Compositing::Emission, OcclusionMode::On },
             std::tuple{ LodScheme::HighQuality, projection, OcclusionMode::Auto },
             std::tuple{ LodScheme::HighQuality, Compositing::Emission, OcclusionMode::Off } })
      {
        request.scheme = scheme;
        request.ratio = ratio;
        request.compositing = compositing;
        request.occlusion = occlusion;
        const RgbaImage       image = render(selector.Select(request).selection);
        const ImageDifference d =
          CompareImages(reference.pixels.data(), image.pixels.data(), image.width * image.height, { 0, 0, 0 });
        std::cout << std::setw(14) << d.rmsDeltaE;
      }
      std::cout << '\n';
    }
  }
  catch (const std::exception & e)
  {
    std::cerr << "tfadProjectionSelection: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
