#include "tfadAtomicFile.h"
#include "tfadCommands.h"
#include "tfadDicomSeriesReader.h"
#include "tfadImageIOFactories.h"
#include "tfadProgressBar.h"

#include <itkImageFileWriter.h>

#include <cmath>
#include <iostream>
#include <memory>

namespace tfad::cli
{
namespace
{
struct ConvertArguments
{
  std::string input;
  std::string output;
  std::string series;
  std::string values = "modality";
  bool        strict = false;
  unsigned    threads = 0;
};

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
    throw std::runtime_error(path + ": cannot write (" + e.GetDescription() + ")");
  }
  file.Commit();
}

/** slope * stored + intercept, in a new image of TPixel. */
template <typename TPixel>
typename itk::Image<TPixel, 3>::Pointer
ModalityImage(const DicomSeries & series)
{
  auto image = itk::Image<TPixel, 3>::New();
  image->CopyInformation(series.image);
  image->SetRegions(series.image->GetLargestPossibleRegion());
  image->Allocate();
  const StoredValueEncoding & e = series.metadata.encoding;
  const std::int16_t *        in = series.image->GetBufferPointer();
  TPixel *                    out = image->GetBufferPointer();
  const std::size_t           count = image->GetLargestPossibleRegion().GetNumberOfPixels();
  for (std::size_t n = 0; n < count; ++n)
  {
    out[n] = static_cast<TPixel>(e.rescaleSlope * in[n] + e.rescaleIntercept);
  }
  return image;
}

void
RunConvert(const ConvertArguments & args)
{
  if (!EndsWith(args.output, ".nrrd") && !EndsWith(args.output, ".mha") && !EndsWith(args.output, ".nii") &&
      !EndsWith(args.output, ".nii.gz"))
  {
    throw std::runtime_error(args.output + ": unsupported output format (use .nrrd, .mha, .nii or .nii.gz)");
  }
  RegisterImageIOFactories();
  DicomReadOptions options;
  options.seriesUID = args.series;
  options.strict = args.strict;
  options.threads = UseThreads(args.threads);
  ProgressBar progress("reading series");
  options.progress = progress.Callback();
  const DicomSeries series = ReadDicomSeries(args.input, options);
  for (const std::string & warning : series.warnings)
  {
    std::cerr << "warning: " << warning << '\n';
  }

  const StoredValueEncoding & e = series.metadata.encoding;
  const bool integralRescale = e.rescaleSlope == std::round(e.rescaleSlope) &&
                               e.rescaleIntercept == std::round(e.rescaleIntercept);
  if (args.values == "stored" || (e.rescaleSlope == 1 && e.rescaleIntercept == 0))
  {
    WriteAtomically(series.image.GetPointer(), args.output);
  }
  else if (integralRescale && std::abs(e.rescaleSlope * series.maximumValue + e.rescaleIntercept) < 32768 &&
           std::abs(e.rescaleSlope * series.minimumValue + e.rescaleIntercept) < 32768)
  {
    // Modality values that are whole numbers within int16 keep the compact type.
    WriteAtomically(ModalityImage<std::int16_t>(series).GetPointer(), args.output);
  }
  else
  {
    WriteAtomically(ModalityImage<float>(series).GetPointer(), args.output);
  }
  std::cout << "wrote " << args.output << " (" << (args.values == "stored" ? "stored values" : "modality values")
            << ")\n";
}
} // namespace

void
RegisterConvertCommand(CLI::App & app)
{
  auto   args = std::make_shared<ConvertArguments>();
  auto * command = app.add_subcommand("convert", "Write a DICOM series as an image file through ITK");
  command->add_option("input", args->input, "DICOM folder or file")->required();
  command->add_option("-o,--output", args->output, "Output image: .nrrd, .mha, .nii or .nii.gz")->required();
  command->add_option("--series", args->series, "SeriesInstanceUID to convert (default: the most slices)");
  command->add_option("--values", args->values, "modality (HU for CT; the default) or stored")
    ->check(CLI::IsMember({ "modality", "stored" }));
  command->add_flag("--strict", args->strict, "Refuse non-uniform slice spacing instead of resampling");
  AddThreadsOption(*command, args->threads);
  command->callback([args] { RunConvert(*args); });
}

} // namespace tfad::cli
