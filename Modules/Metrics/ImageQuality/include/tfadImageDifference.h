#ifndef tfadImageDifference_h
#define tfadImageDifference_h

#include <array>
#include <cstddef>
#include <vector>

namespace tfad
{
/** \brief How far a rendered image is from a reference, per pixel and in summary.
 *
 * Both images are premultiplied linear RGBA; each is composited over the background before
 * conversion to CIELUV.
 */
struct ImageDifference
{
  std::vector<float> deltaE;        ///< per pixel
  double             rmsDeltaE = 0; ///< ΔE_RMS
  double             fractionAbove6 = 0; ///< ΔE6: share of pixels with ΔE > 6
  double             maxDeltaE = 0;
  double             psnr = 0;      ///< of the composited RGB, peak 1; infinite for identical images
};

/** Compares two images of `pixels` RGBA values each (premultiplied, linear). */
ImageDifference CompareImages(const float * rgbaA, const float * rgbaB, std::size_t pixels,
                              const std::array<double, 3> & background = { 0, 0, 0 });

/** \brief The ΔE map in the colours of the paper's figure 4: 8-bit RGB per pixel.
 *
 * Below ΔE 6 black to blue; above it green, yellow, and red from ΔE 30 on.
 */
std::vector<unsigned char> DeltaEMapRgb8(const std::vector<float> & deltaE);

/** RMSE and PSNR of a volume against a reference, with the 12-bit peak 4095. */
struct VolumeDifference
{
  double rmse = 0;
  double psnr = 0; ///< infinite when identical
};
VolumeDifference CompareVolumes(const short * a, const short * b, std::size_t voxels);

} // namespace tfad

#endif
