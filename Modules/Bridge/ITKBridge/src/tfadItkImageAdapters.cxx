#include "tfadItkImageAdapters.h"

#include "tfadMemoryLimit.h"

#include <algorithm>

namespace tfad
{
ImageGeometry
GeometryOf(const itk::ImageBase<3> & image)
{
  ImageGeometry g;
  const auto    size = image.GetLargestPossibleRegion().GetSize();
  for (unsigned a = 0; a < 3; ++a)
  {
    g.size[a] = size[a];
    g.spacing[a] = image.GetSpacing()[a];
    g.origin[a] = image.GetOrigin()[a];
    for (unsigned w = 0; w < 3; ++w)
    {
      g.axes[a][w] = image.GetDirection()[w][a];
    }
  }
  return g;
}

void
SetGeometry(itk::ImageBase<3> & image, const ImageGeometry & geometry)
{
  itk::ImageBase<3>::SizeType      size;
  itk::ImageBase<3>::SpacingType   spacing;
  itk::ImageBase<3>::PointType     origin;
  itk::ImageBase<3>::DirectionType direction;
  for (unsigned a = 0; a < 3; ++a)
  {
    size[a] = geometry.size[a];
    spacing[a] = geometry.spacing[a];
    origin[a] = geometry.origin[a];
    for (unsigned w = 0; w < 3; ++w)
    {
      direction[w][a] = geometry.axes[a][w];
    }
  }
  image.SetLargestPossibleRegion(itk::ImageBase<3>::RegionType(size));
  image.SetSpacing(spacing);
  image.SetOrigin(origin);
  image.SetDirection(direction);
}

StoredImage::Pointer
MakeStoredImage(const ImageGeometry & geometry, const std::string & source)
{
  RequireMemory({ geometry.size[0], geometry.size[1], geometry.size[2], sizeof(std::int16_t) }, source + ": the volume");
  auto image = StoredImage::New();
  SetGeometry(*image, geometry);
  image->SetBufferedRegion(image->GetLargestPossibleRegion());
  image->SetRequestedRegion(image->GetLargestPossibleRegion());
  image->Allocate();
  return image;
}

itk::Point<double, 3>
ToItkPoint(const glm::dvec3 & p)
{
  itk::Point<double, 3> out;
  for (unsigned a = 0; a < 3; ++a)
  {
    out[a] = p[int(a)];
  }
  return out;
}

itk::Vector<double, 3>
ToItkVector(const glm::dvec3 & v)
{
  itk::Vector<double, 3> out;
  for (unsigned a = 0; a < 3; ++a)
  {
    out[a] = v[int(a)];
  }
  return out;
}

glm::dvec3
FromItk(const itk::Point<double, 3> & p)
{
  return { p[0], p[1], p[2] };
}

glm::dvec3
FromItk(const itk::Vector<double, 3> & v)
{
  return { v[0], v[1], v[2] };
}

} // namespace tfad
