#ifndef tfadDicomSeriesReader_h
#define tfadDicomSeriesReader_h

#include "tfadDicomVolumeReader.h"
#include "tfadItkImageAdapters.h"

namespace tfad
{
/** \brief A series read into `itk::Image<int16_t,3>` of stored values (ReadDicomVolume's voxels). */
struct DicomSeries : DicomVolume
{
  StoredImage::Pointer image;
};

/** \brief ReadDicomVolume into an ITK image, allocated once at its final size. */
DicomSeries ReadDicomSeries(const std::string & path, const DicomReadOptions & options);

} // namespace tfad

#endif
