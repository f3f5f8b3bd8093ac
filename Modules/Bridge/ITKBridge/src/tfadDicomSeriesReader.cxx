#include "tfadDicomSeriesReader.h"

namespace tfad
{
DicomSeries
ReadDicomSeries(const std::string & path, const DicomReadOptions & options)
{
  StoredImage::Pointer image;
  DicomSeries          series;
  static_cast<DicomVolume &>(series) = ReadDicomVolume(path, options, [&](const ImageGeometry & geometry) {
    image = MakeStoredImage(geometry, path);
    return image->GetBufferPointer();
  });
  series.image = image;
  return series;
}

} // namespace tfad
