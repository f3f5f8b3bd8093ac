#include "tfadItkMetaData.h"

#include <itkMetaDataObject.h>

#include <cmath>

namespace tfad
{
void
PutVolumeTags(itk::MetaDataDictionary & dictionary, const VolumeTags & tags)
{
  const StoredValueEncoding & e = tags.encoding;
  itk::EncapsulateMetaData<int>(dictionary, "tfad.BitsAllocated", e.bitsAllocated);
  itk::EncapsulateMetaData<int>(dictionary, "tfad.BitsStored", e.bitsStored);
  itk::EncapsulateMetaData<int>(dictionary, "tfad.HighBit", e.highBit);
  itk::EncapsulateMetaData<int>(dictionary, "tfad.PixelRepresentation", e.isSigned ? 1 : 0);
  itk::EncapsulateMetaData<double>(dictionary, "tfad.RescaleSlope", e.rescaleSlope);
  itk::EncapsulateMetaData<double>(dictionary, "tfad.RescaleIntercept", e.rescaleIntercept);
  itk::EncapsulateMetaData<std::string>(dictionary, "tfad.RescaleType", e.rescaleType);
  if (e.paddingValue)
  {
    itk::EncapsulateMetaData<int>(dictionary, "tfad.PaddingValue", *e.paddingValue);
  }
  itk::EncapsulateMetaData<std::string>(dictionary, "tfad.Modality", tags.modality);
  itk::EncapsulateMetaData<std::string>(dictionary, "tfad.SeriesInstanceUID", tags.seriesInstanceUID);
  itk::EncapsulateMetaData<std::string>(dictionary, "tfad.Values", tags.modalityValues ? "modality" : "stored");
}

VolumeTags
VolumeTagsOf(const itk::MetaDataDictionary & dictionary)
{
  VolumeTags            tags;
  StoredValueEncoding & e = tags.encoding;
  e = StoredValueEncoding::PlainInt16();
  int representation = 1, padding = 0;
  itk::ExposeMetaData<int>(dictionary, "tfad.BitsAllocated", e.bitsAllocated);
  itk::ExposeMetaData<int>(dictionary, "tfad.BitsStored", e.bitsStored);
  itk::ExposeMetaData<int>(dictionary, "tfad.HighBit", e.highBit);
  if (itk::ExposeMetaData<int>(dictionary, "tfad.PixelRepresentation", representation))
  {
    e.isSigned = representation == 1;
  }
  itk::ExposeMetaData<double>(dictionary, "tfad.RescaleSlope", e.rescaleSlope);
  itk::ExposeMetaData<double>(dictionary, "tfad.RescaleIntercept", e.rescaleIntercept);
  itk::ExposeMetaData<std::string>(dictionary, "tfad.RescaleType", e.rescaleType);
  if (itk::ExposeMetaData<int>(dictionary, "tfad.PaddingValue", padding))
  {
    e.paddingValue = padding;
  }
  itk::ExposeMetaData<std::string>(dictionary, "tfad.Modality", tags.modality);
  itk::ExposeMetaData<std::string>(dictionary, "tfad.SeriesInstanceUID", tags.seriesInstanceUID);
  std::string values;
  tags.modalityValues = itk::ExposeMetaData<std::string>(dictionary, "tfad.Values", values) && values == "modality";
  return tags;
}

StoredValueEncoding
EncodingOf(const itk::MetaDataDictionary & dictionary)
{
  const VolumeTags tags = VolumeTagsOf(dictionary);
  if (!tags.modalityValues)
  {
    return tags.encoding;
  }
  StoredValueEncoding e = tags.encoding.AsInt16();
  if (e.paddingValue)
  {
    e.paddingValue = int(std::lround(e.rescaleSlope * *e.paddingValue + e.rescaleIntercept));
  }
  e.rescaleSlope = 1;
  e.rescaleIntercept = 0;
  return e;
}

} // namespace tfad
