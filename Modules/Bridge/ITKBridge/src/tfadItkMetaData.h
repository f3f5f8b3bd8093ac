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
 * "tfad.PaddingValue" (int, only when there is one), "tfad.Level" (int, the level read) and
 * "tfad.Values" ("modality": the image holds slope * stored + intercept; "stored", or absent:
 * the stored values themselves). The encoding tags always describe the stored values.
 */
struct VolumeTags
{
  StoredValueEncoding encoding;
  std::string         modality;
  std::string         seriesInstanceUID;
  bool                modalityValues = false; ///< the voxels are slope * stored + intercept
};

void PutVolumeTags(itk::MetaDataDictionary & dictionary, const VolumeTags & tags);

/** The tags a dictionary holds; an image without them holds stored values as they are:
 *  16 bits signed, slope 1, intercept 0, no rescale type or modality. */
VolumeTags VolumeTagsOf(const itk::MetaDataDictionary & dictionary);

/** The encoding of the values the image holds: the stored values' (VolumeTagsOf), or for modality
 *  values slope 1, intercept 0 and the padding value rescaled. */
StoredValueEncoding EncodingOf(const itk::MetaDataDictionary & dictionary);

} // namespace tfad

#endif
