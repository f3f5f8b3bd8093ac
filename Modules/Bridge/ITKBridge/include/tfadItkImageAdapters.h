#ifndef tfadItkImageAdapters_h
#define tfadItkImageAdapters_h

#include "tfadImageGeometry.h"

#include <itkImage.h>

#include <cstdint>

namespace tfad
{
using StoredImage = itk::Image<std::int16_t, 3>;

/** The geometry of an ITK image in plain terms (largest possible region). */
ImageGeometry GeometryOf(const itk::ImageBase<3> & image);

/** Gives an ITK image this geometry (largest region, spacing, origin, direction); allocates nothing. */
void SetGeometry(itk::ImageBase<3> & image, const ImageGeometry & geometry);

/** An allocated image of the geometry; refuses (std::runtime_error "<source>: the volume needs ...")
 *  an allocation past the memory limit (tfadMemoryLimit.h). */
StoredImage::Pointer MakeStoredImage(const ImageGeometry & geometry, const std::string & source);

/** ITK's point and vector types and the cores' glm ones. */
itk::Point<double, 3>  ToItkPoint(const glm::dvec3 & p);
itk::Vector<double, 3> ToItkVector(const glm::dvec3 & v);
glm::dvec3             FromItk(const itk::Point<double, 3> & p);
glm::dvec3             FromItk(const itk::Vector<double, 3> & v);

} // namespace tfad

#endif
