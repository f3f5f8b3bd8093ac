#ifndef tfadItkMetaData_h
#define tfadItkMetaData_h

#include "tfadStoredValueEncoding.h"

#include <itkMetaDataDictionary.h>

#include <string>

namespace tfad
{
/** \brief The description of a volume that travels in ITK's meta-data dictionary.
 *
 * Keys (TFADImageIO puts them there on reading and takes them from there on writing):
 * "tfad.BitsAllocated", "tfad.BitsStored", "tfad.HighBit" (int), "tfad.PixelRepresentation"
 * (int, 1 = signed), "tfad.RescaleSlope", "tfad.RescaleIntercept" (double),
 * "tfad.RescaleType", "tfad.Modality", "tfad.SeriesInstanceUID" (std::string),
 * "tfad.PaddingValue" (int, only when there is one) and "tfad.Level" (int, the level read).
 */
struct VolumeTags
{
  StoredValueEncoding encoding;
  std::string         modality;
  std::string         seriesInstanceUID;
};

void PutVolumeTags(itk::MetaDataDictionary & dictionary, const VolumeTags & tags);

/** The tags a dictionary holds; an image without them holds stored values as they are:
 *  16 bits signed, slope 1, intercept 0, no rescale type or modality. */
VolumeTags VolumeTagsOf(const itk::MetaDataDictionary & dictionary);

/** VolumeTagsOf(dictionary).encoding. */
StoredValueEncoding EncodingOf(const itk::MetaDataDictionary & dictionary);

} // namespace tfad

#endif
