#include "tfadVolumeInput.h"

#include "tfadImageIOFactories.h"

#include <itkImageFileReader.h>

#include <cmath>

namespace tfad::cli
{
namespace
{
bool
EndsWith(const std::string & text, const std::string & suffix)
{
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}
} // namespace

bool
IsImageFile(const std::string & path)
{
  for (const char * extension : { ".nrrd", ".nhdr", ".mha", ".mhd", ".nii", ".nii.gz" })
  {
    if (EndsWith(path, extension))
    {
      return true;
    }
  }
  return false;
}

InputVolume
ReadInputVolume(const std::string & path, const SeriesOptions & options,
                const ProgressCallback & progress)
{
  InputVolume input;
  if (IsImageFile(path))
  {
    RegisterImageIOFactories();
    // Read as double first so values that int16 cannot hold are refused, not wrapped.
    using Wide = itk::Image<double, 3>;
    auto reader = itk::ImageFileReader<Wide>::New();
    reader->SetFileName(path);
    try
    {
      reader->Update();
    }
    catch (const itk::ExceptionObject & e)
    {
      throw std::runtime_error(path + ": cannot read (" + std::string(e.GetDescription()) + ")");
    }
    const Wide * wide = reader->GetOutput();
    input.image = StoredImage::New();
    input.image->CopyInformation(wide);
    input.image->SetRegions(wide->GetLargestPossibleRegion());
    input.image->Allocate();
    const double *    in = wide->GetBufferPointer();
    std::int16_t *    out = input.image->GetBufferPointer();
    const std::size_t count = wide->GetLargestPossibleRegion().GetNumberOfPixels();
    for (std::size_t n = 0; n < count; ++n)
    {
      if (in[n] != std::round(in[n]) || in[n] < -32768 || in[n] > 32767)
      {
        throw std::runtime_error(path + ": voxel value " + std::to_string(in[n]) +
                                 " is not an integer that int16 can hold; not supported");
      }
      out[n] = static_cast<std::int16_t>(in[n]);
    }
    // An image file carries no rescale: its values are stored values as they are.
    input.encoding.bitsStored = 16;
    input.encoding.highBit = 15;
    input.encoding.isSigned = true;
    input.encoding.rescaleIntercept = 0;
    input.encoding.rescaleType.clear();
    return input;
  }

  DicomReadOptions read;
  read.seriesUID = options.series;
  read.strict = options.strict;
  read.progress = progress;
  DicomSeries series = ReadDicomSeries(path, read);
  input.image = series.image;
  input.encoding = series.metadata.encoding;
  input.modality = series.metadata.modality;
  input.seriesInstanceUID = series.metadata.seriesInstanceUID;
  input.warnings = series.warnings;
  return input;
}

} // namespace tfad::cli
