#include "tfadImageOutput.h"

#include "tfadAtomicFile.h"
#include "tfadImageFileCompleteness.h"
#include "tfadImageIOFactories.h"
#include "tfadItkErrors.h"

#include <itkImageFileWriter.h>

#include <algorithm>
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

template <typename TImage>
void
WriteAtomically(const TImage * image, const std::string & path)
{
  AtomicFile file(path);
  auto       writer = itk::ImageFileWriter<TImage>::New();
  writer->SetInput(image);
  writer->SetFileName(file.TemporaryPath());
  writer->UseCompressionOn();
  try
  {
    writer->Update();
  }
  catch (const itk::ExceptionObject & e)
  {
    throw std::runtime_error(path + ": cannot write (" + ItkProblem(e) + ")");
  }
  // ITK's writers do not report a full disk: read back what reached the file.
  try
  {
    RequireCompleteImageFile(file.TemporaryPath(), image->GetLargestPossibleRegion().GetNumberOfPixels() *
                                                     sizeof(typename TImage::PixelType));
  }
  catch (const std::runtime_error & e)
  {
    // The problem without the temporary's name, which the user never sees.
    std::string problem = e.what();
    problem = problem.substr(problem.find(": ") + 2);
    if (const auto at = problem.find(file.TemporaryPath() + ": "); at != std::string::npos)
    {
      problem.erase(at, file.TemporaryPath().size() + 2);
    }
    throw std::runtime_error(path + ": cannot write; read back, the file " + problem);
  }
  file.Commit();
}

/** slope * stored + intercept, in a new image of TPixel. */
template <typename TPixel>
typename itk::Image<TPixel, 3>::Pointer
ModalityImage(const StoredImage & stored, const StoredValueEncoding & e)
{
  auto image = itk::Image<TPixel, 3>::New();
  image->CopyInformation(&stored);
  image->SetRegions(stored.GetLargestPossibleRegion());
  image->Allocate();
  const std::size_t count = image->GetLargestPossibleRegion().GetNumberOfPixels();
  std::transform(stored.GetBufferPointer(), stored.GetBufferPointer() + count, image->GetBufferPointer(),
                 [&](std::int16_t v) { return static_cast<TPixel>(e.rescaleSlope * v + e.rescaleIntercept); });
  return image;
}
} // namespace

bool
IsWritableImageFile(const std::string & path)
{
  return EndsWith(path, ".nrrd") || EndsWith(path, ".mha") || EndsWith(path, ".nii") || EndsWith(path, ".nii.gz");
}

void
RequireWritableImageFile(const std::string & path)
{
  if (!IsWritableImageFile(path))
  {
    throw std::runtime_error(path + ": unsupported output format (use .nrrd, .mha, .nii or .nii.gz)");
  }
}

void
WriteImageFile(const StoredImage & image, const StoredValueEncoding & e, bool modalityValues, const std::string & path)
{
  RequireWritableImageFile(path);
  RegisterImageIOFactories();
  const std::int16_t * values = image.GetBufferPointer();
  const std::size_t    count = image.GetLargestPossibleRegion().GetNumberOfPixels();
  const auto [low, high] = std::minmax_element(values, values + count);
  const double lowest = e.rescaleSlope * (e.rescaleSlope >= 0 ? *low : *high) + e.rescaleIntercept;
  const double highest = e.rescaleSlope * (e.rescaleSlope >= 0 ? *high : *low) + e.rescaleIntercept;
  const bool   integral = e.rescaleSlope == std::round(e.rescaleSlope) && e.rescaleIntercept == std::round(e.rescaleIntercept);
  if (!modalityValues || (e.rescaleSlope == 1 && e.rescaleIntercept == 0))
  {
    WriteAtomically(&image, path);
  }
  else if (integral && lowest >= -32768 && highest <= 32767)
  {
    WriteAtomically(ModalityImage<std::int16_t>(image, e).GetPointer(), path);
  }
  else
  {
    WriteAtomically(ModalityImage<float>(image, e).GetPointer(), path);
  }
}

} // namespace tfad::cli
