#include "tfadImageOutput.h"

#include "tfadAtomicFile.h"
#include "tfadImageFileCompleteness.h"
#include "tfadImageIOFactories.h"
#include "tfadItkErrors.h"

#include <itkImageFileWriter.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <cmath>

namespace tfad::cli
{
namespace
{
namespace fs = std::filesystem;

bool
EndsWith(const std::string & text, const std::string & suffix)
{
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/** The voxel file of a MetaImage header written as `header`: beside it, with its stem. */
fs::path
MetaImageDataFile(const std::string & header)
{
  return fs::path(header).replace_extension(".raw");
}

/** Removes a file, if it is still there, when it goes out of scope. */
struct RemovedAtExit
{
  fs::path path;
  ~RemovedAtExit()
  {
    std::error_code ignored;
    if (!path.empty())
    {
      fs::remove(path, ignored);
    }
  }
};

/** A MetaImage header (.mhd) names its voxel file: the one written beside the temporary header
 *  takes the final name, and the header is made to name it, before the header is committed. */
void
MoveMetaImageData(const AtomicFile & header)
{
  const fs::path written = MetaImageDataFile(header.TemporaryPath()), final = MetaImageDataFile(header.FinalPath());
  std::ifstream  in(header.TemporaryPath());
  std::string    text, line;
  while (std::getline(in, line))
  {
    text += (line.rfind("ElementDataFile", 0) == 0 ? "ElementDataFile = " + final.filename().string() : line) + '\n';
  }
  in.close();
  std::ofstream out(header.TemporaryPath(), std::ios::trunc);
  out << text;
  out.close();
  std::error_code error;
  fs::rename(written, final, error);
  if (!out || error)
  {
    throw std::runtime_error(final.string() + ": cannot write (" + (error ? error.message() : "header") + ")");
  }
}

template <typename TImage>
void
WriteAtomically(const TImage * image, const std::string & path)
{
  AtomicFile file(path);
  const bool metaImage = EndsWith(path, ".mhd");
  // A failed write leaves no voxel file of the temporary header behind.
  const RemovedAtExit leftover{ metaImage ? MetaImageDataFile(file.TemporaryPath()) : fs::path() };
  auto writer = itk::ImageFileWriter<TImage>::New();
  writer->SetInput(image);
  writer->SetFileName(file.TemporaryPath());
  writer->SetUseCompression(!metaImage); // .mhd: a header and a plain .raw, as other tools expect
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
  if (metaImage)
  {
    MoveMetaImageData(file);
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

const std::vector<std::string> &
WritableImageExtensions()
{
  static const std::vector<std::string> extensions{ ".nrrd", ".mha", ".mhd", ".nii", ".nii.gz" };
  return extensions;
}

std::vector<std::string>
ImageFileOutputs(const std::string & path)
{
  if (EndsWith(path, ".mhd"))
  {
    return { path, MetaImageDataFile(path).string() };
  }
  return { path };
}

bool
IsWritableImageFile(const std::string & path)
{
  for (const std::string & extension : WritableImageExtensions())
  {
    if (EndsWith(path, extension))
    {
      return true;
    }
  }
  return false;
}

void
RequireWritableImageFile(const std::string & path)
{
  if (!IsWritableImageFile(path))
  {
    throw std::runtime_error(path + ": unsupported output format (use .nrrd, .mha, .mhd, .nii or .nii.gz)");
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
