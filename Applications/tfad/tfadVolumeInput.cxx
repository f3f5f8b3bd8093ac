#include "tfadVolumeInput.h"

#include "tfadImageFileCompleteness.h"
#include "tfadImageIOFactories.h"
#include "tfadItkErrors.h"
#include "tfadMemoryLimit.h"

#include <itkImageFileReader.h>
#include <itkImageIOFactory.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace tfad::cli
{
namespace
{
template <typename TPixel>
typename itk::Image<TPixel, 3>::Pointer
ReadImage(const std::string & path)
{
  auto reader = itk::ImageFileReader<itk::Image<TPixel, 3>>::New();
  reader->SetFileName(path);
  try
  {
    reader->Update();
  }
  catch (const itk::ExceptionObject & e)
  {
    throw std::runtime_error(path + ": cannot read (" + ItkProblem(e) + ")");
  }
  return reader->GetOutput();
}

/** Voxels of another type into int16, refusing any value int16 does not hold exactly. */
template <typename TPixel>
StoredImage::Pointer
ConvertToStored(const std::string & path)
{
  const auto        native = ReadImage<TPixel>(path);
  auto              image = StoredImage::New();
  image->CopyInformation(native);
  image->SetRegions(native->GetLargestPossibleRegion());
  image->Allocate();
  const TPixel *    in = native->GetBufferPointer();
  std::int16_t *    out = image->GetBufferPointer();
  const std::size_t count = native->GetLargestPossibleRegion().GetNumberOfPixels();
  for (std::size_t n = 0; n < count; ++n)
  {
    const double value = double(in[n]);
    if (!(value == std::round(value) && value >= -32768 && value <= 32767))
    {
      throw std::runtime_error(path + ": voxel value " + std::to_string(value) +
                               " is not an integer that int16 can hold; not supported");
    }
    out[n] = static_cast<std::int16_t>(value);
  }
  return image;
}

/** \brief An image file's voxels as int16, read in their own type.
 *
 * Types whose every value int16 holds (int8, uint8, int16) are read straight into the int16
 * image, holding the volume once; others are read as they are and converted with a check.
 */
StoredImage::Pointer
ReadStoredImageFile(const std::string & path)
{
  RegisterImageIOFactories();
  auto io = itk::ImageIOFactory::CreateImageIO(path.c_str(), itk::ImageIOFactory::FileModeEnum::ReadMode);
  if (!io)
  {
    throw std::runtime_error(path + ": cannot read (no image reader recognises the file)");
  }
  try
  {
    io->SetFileName(path);
    io->ReadImageInformation();
  }
  catch (const itk::ExceptionObject & e)
  {
    throw std::runtime_error(path + ": cannot read (" + ItkProblem(e) + ")");
  }
  RequireCompleteImageFile(path, io->GetImageSizeInBytes());
  if (io->GetNumberOfDimensions() == 3)
  {
    ImageGeometry geometry;
    for (unsigned a = 0; a < 3; ++a)
    {
      geometry.size[a] = io->GetDimensions(a);
      geometry.spacing[int(a)] = io->GetSpacing(a);
      geometry.origin[int(a)] = io->GetOrigin(a);
      const std::vector<double> direction = io->GetDirection(a);
      geometry.axes[a] = { direction[0], direction[1], direction[2] };
    }
    if (const std::string problem = GeometryProblem(geometry); !problem.empty())
    {
      throw std::runtime_error(path + ": geometry: " + problem);
    }
  }
  // Read in its own type, then (unless int16 holds it as read) converted into int16.
  RequireMemory({ io->GetImageSizeInBytes() + io->GetImageSizeInPixels() * sizeof(std::int16_t) }, path + ": the volume");
  if (io->GetNumberOfComponents() != 1)
  {
    throw std::runtime_error(path + ": " + std::to_string(io->GetNumberOfComponents()) +
                             " components per voxel; a volume of one value per voxel is needed");
  }
  using IOComponent = itk::IOComponentEnum;
  switch (io->GetComponentType())
  {
    case IOComponent::CHAR:
    case IOComponent::UCHAR:
    case IOComponent::SHORT:
      return ReadImage<std::int16_t>(path);
    case IOComponent::USHORT:
      return ConvertToStored<std::uint16_t>(path);
    case IOComponent::INT:
      return ConvertToStored<std::int32_t>(path);
    case IOComponent::UINT:
      return ConvertToStored<std::uint32_t>(path);
    case IOComponent::FLOAT:
      return ConvertToStored<float>(path);
    default:
      return ConvertToStored<double>(path);
  }
}

bool
EndsWith(const std::string & text, const std::string & suffix)
{
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}
} // namespace

VolumeDescription
DescribeInput(const InputVolume & input)
{
  VolumeDescription volume;
  volume.geometry = GeometryOf(*input.image);
  volume.encoding = input.encoding;
  volume.modality = input.modality;
  volume.seriesInstanceUID = input.seriesInstanceUID;
  volume.resampled = input.resampled;
  volume.sourceAttributes = input.sourceAttributes;
  return volume;
}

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
    input.image = ReadStoredImageFile(path);
    // An image file carries no rescale: its values are stored values as they are.
    input.encoding = StoredValueEncoding::PlainInt16();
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
  input.resampled = series.resampled;
  input.sourceAttributes = series.metadata.sourceAttributes;
  return input;
}

} // namespace tfad::cli
