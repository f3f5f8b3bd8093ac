#include "tfadDicomSeriesReader.h"

#include "tfadParallel.h"

#include <gdcmTrace.h>
#include <itkCommand.h>
#include <itkGDCMImageIO.h>
#include <itkImageSeriesReader.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

namespace tfad
{
namespace
{
using ModalityImage = itk::Image<float, 3>;

std::string
FileName(const SliceHeader & slice)
{
  return std::filesystem::path(slice.path).filename().string();
}

[[noreturn]] void
Fail(const std::string & where, const std::string & what)
{
  throw std::runtime_error(where + ": " + what);
}

/** Everything about the chosen series that can be refused before reading any pixel. */
void
Validate(const SeriesEntry & series, const std::string & path, const DicomReadOptions & options)
{
  const SliceHeader & first = series.slices.front();
  for (const SliceHeader & s : series.slices)
  {
    const std::string where = s.path;
    if (s.samplesPerPixel != 1 || (s.photometricInterpretation != "MONOCHROME1" &&
                                   s.photometricInterpretation != "MONOCHROME2" && !s.photometricInterpretation.empty()))
    {
      Fail(where, "colour images are not supported (SamplesPerPixel " + std::to_string(s.samplesPerPixel) + ", " +
                    s.photometricInterpretation + ")");
    }
    if (s.numberOfFrames > 1)
    {
      Fail(where, "multi-frame images are not supported (" + std::to_string(s.numberOfFrames) + " frames)");
    }
    if (s.rows == 0 || s.columns == 0)
    {
      Fail(where, "the image has no rows or columns");
    }
    if (s.encoding.bitsAllocated != 8 && s.encoding.bitsAllocated != 16)
    {
      Fail(where, "BitsAllocated " + std::to_string(s.encoding.bitsAllocated) +
                    " is not supported (8 or 16; stored values must fit in int16)");
    }
    if (s.rows != first.rows || s.columns != first.columns)
    {
      Fail(path, "slices of conflicting sizes in series " + series.seriesInstanceUID + ": " +
                   std::to_string(first.columns) + "x" + std::to_string(first.rows) + " in " + FileName(first) +
                   ", " + std::to_string(s.columns) + "x" + std::to_string(s.rows) + " in " + FileName(s));
    }
    if (s.encoding.rescaleSlope != first.encoding.rescaleSlope ||
        s.encoding.rescaleIntercept != first.encoding.rescaleIntercept)
    {
      Fail(path, "rescale slope/intercept differ between " + FileName(first) + " and " + FileName(s) +
                   "; per-slice rescale is not supported");
    }
    if (series.slices.size() > 1)
    {
      if (!s.imagePosition || !s.imageOrientation)
      {
        Fail(where, "no ImagePositionPatient/ImageOrientationPatient: slices cannot be placed");
      }
      for (std::size_t n = 0; n < 6; ++n)
      {
        if (std::abs((*s.imageOrientation)[n] - (*first.imageOrientation)[n]) > 1e-4)
        {
          Fail(path, "slices of different orientations in one series (" + FileName(first) + ", " + FileName(s) + ")");
        }
      }
    }
  }
  if (first.encoding.rescaleSlope == 0)
  {
    Fail(first.path, "RescaleSlope is 0");
  }
  if (series.slices.size() < options.minimumSlices)
  {
    Fail(path, "series " + series.seriesInstanceUID + " has " + std::to_string(series.slices.size()) +
                 " slice(s); a volume needs at least " + std::to_string(options.minimumSlices));
  }
}

SliceStackGeometry
Analyze(const SeriesEntry & series)
{
  const SliceHeader &  first = series.slices.front();
  std::vector<glm::dvec3> positions;
  for (const SliceHeader & s : series.slices)
  {
    positions.push_back(s.imagePosition.value_or(glm::dvec3{ 0, 0, 0 }));
  }
  const auto orientation = first.imageOrientation.value_or(std::array<double, 6>{ 1, 0, 0, 0, 1, 0 });
  const auto spacing = first.pixelSpacing.value_or(std::array<double, 2>{ 1, 1 });
  return AnalyzeSliceStack(positions, { orientation[0], orientation[1], orientation[2] },
                           { orientation[3], orientation[4], orientation[5] }, spacing[1], spacing[0], first.columns,
                           first.rows);
}

/** Reads the pixels in stack order through ITK into modality values. */
ModalityImage::Pointer
ReadPixels(const SeriesEntry & series, const SliceStackGeometry & stack, const DicomReadOptions & options)
{
  using Reader = itk::ImageSeriesReader<ModalityImage>;
  auto                     reader = Reader::New();
  std::vector<std::string> files;
  for (std::size_t k : stack.order)
  {
    files.push_back(series.slices[k].path);
  }
  // GDCM's complaints about vendors' private tags are noise to our users; real problems throw.
  gdcm::Trace::WarningOff();
  gdcm::Trace::DebugOff();
  reader->SetImageIO(itk::GDCMImageIO::New());
  reader->SetFileNames(files);
  reader->SetSpacingWarningRelThreshold(std::numeric_limits<double>::infinity()); // we measure spacing ourselves
  if (options.progress)
  {
    auto observer = itk::CStyleCommand::New();
    observer->SetClientData(const_cast<DicomReadOptions *>(&options));
    observer->SetConstCallback([](const itk::Object * caller, const itk::EventObject &, void * data) {
      static_cast<const DicomReadOptions *>(data)->progress(static_cast<const itk::ProcessObject *>(caller)->GetProgress());
    });
    reader->AddObserver(itk::ProgressEvent(), observer);
  }
  try
  {
    reader->Update();
  }
  catch (const itk::ExceptionObject & e)
  {
    Fail(std::filesystem::path(files.front()).parent_path().string(),
         std::string("cannot read the pixel data: ") + e.GetDescription());
  }
  return reader->GetOutput();
}
} // namespace

DicomSeries
ReadDicomSeries(const std::string & path, const DicomReadOptions & options)
{
  DicomSeries         result;
  const DirectoryScan scan = ScanDicomPath(path);
  std::string         choice;
  const SeriesEntry & series = SelectSeries(scan, options.seriesUID, choice);
  result.notes = scan.notes;
  if (!choice.empty())
  {
    result.notes.push_back(choice);
  }
  Validate(series, path, options);

  const SliceHeader & first = series.slices.front();
  SeriesMetadata &    meta = result.metadata;
  meta.seriesInstanceUID = series.seriesInstanceUID;
  meta.studyInstanceUID = first.studyInstanceUID;
  meta.seriesDescription = first.seriesDescription;
  meta.modality = first.modality;
  meta.encoding = first.encoding;
  meta.windowCenter = first.windowCenter;
  meta.windowWidth = first.windowWidth;
  meta.gantryTiltTag = first.gantryTiltTag;
  meta.fileCount = series.slices.size();

  try
  {
    result.stack = Analyze(series);
  }
  catch (const std::runtime_error & e)
  {
    Fail(path, e.what());
  }
  const SliceStackGeometry & stack = result.stack;
  if (!stack.IsUniform() && options.strict)
  {
    Fail(path, stack.DescribeSpacing() + "; refused (--strict)");
  }

  const ModalityImage::Pointer modality = ReadPixels(series, stack, options);
  const float *                values = modality->GetBufferPointer();
  const std::size_t            count = modality->GetLargestPossibleRegion().GetNumberOfPixels();
  std::vector<std::int16_t>    stored(count);
  const double                 slope = meta.encoding.rescaleSlope, intercept = meta.encoding.rescaleIntercept;
  double                       low = std::numeric_limits<double>::infinity(), high = -low;
  for (std::size_t n = 0; n < count; ++n)
  {
    const double value = std::round((double(values[n]) - intercept) / slope);
    low = std::min(low, value);
    high = std::max(high, value);
    stored[n] = static_cast<std::int16_t>(std::clamp(value, -32768.0, 32767.0));
  }
  if (low < -32768 || high > 32767)
  {
    Fail(path, "stored values range from " + std::to_string(long(low)) + " to " + std::to_string(long(high)) +
                 ", which int16 cannot hold; not supported");
  }
  result.minimumValue = int(low);
  result.maximumValue = int(high);

  if (stack.IsTilted() || !stack.IsUniform())
  {
    std::vector<const std::int16_t *> slices;
    for (std::size_t k = 0; k < stack.order.size(); ++k)
    {
      slices.push_back(stored.data() + k * stack.columns * stack.rows);
    }
    const auto fill = static_cast<std::int16_t>(meta.encoding.paddingValue.value_or(result.minimumValue));
    result.image = ToStoredImage(ResampleSliceStack(stack, slices, fill));
    result.resampled = true;
    if (stack.IsTilted())
    {
      result.warnings.push_back("gantry tilt of " + std::to_string(stack.tiltDegrees) +
                                " degrees measured from ImagePositionPatient: resampled onto an orthogonal grid so "
                                "that every slice lies where the DICOM positions say");
    }
    if (!stack.IsUniform())
    {
      result.warnings.push_back(stack.DescribeSpacing() + ": resampled to uniform spacing");
    }
  }
  else
  {
    result.image = MakeStoredImage(stack.NativeGeometry());
    std::copy(stored.begin(), stored.end(), result.image->GetBufferPointer());
  }
  return result;
}

} // namespace tfad
