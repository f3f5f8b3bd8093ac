#include "tfadCommands.h"
#include "tfadDicomSeriesReader.h"
#include "tfadImageOutput.h"
#include "tfadProgressBar.h"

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
  bool        force = false;
  unsigned    threads = 0;
};

void
RunConvert(const ConvertArguments & args)
{
  RequireWritableImageFile(args.output);
  for (const std::string & file : ImageFileOutputs(args.output))
  {
    RequireFileOutput(file, args.force);
  }
  UseThreads(args.threads);
  DicomReadOptions options;
  options.seriesUID = args.series;
  options.strict = args.strict;
  ProgressBar progress("reading series");
  options.progress = progress.Callback();
  const DicomSeries series = ReadDicomSeries(args.input, options);
  for (const std::string & warning : series.warnings)
  {
    std::cerr << "warning: " << warning << '\n';
  }
  WriteImageFile(*series.image, series.metadata.encoding, args.values == "modality", args.output);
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
  command->add_option("-o,--output", args->output, "Output image: .nrrd, .mha, .mhd (with its .raw), .nii or .nii.gz")->required();
  command->add_option("--series", args->series, "SeriesInstanceUID to convert (default: the most slices)");
  command->add_option("--values", args->values, "modality (HU for CT; the default) or stored")
    ->check(CLI::IsMember({ "modality", "stored" }));
  command->add_flag("--strict", args->strict, "Refuse non-uniform slice spacing instead of resampling");
  AddForceOption(*command, args->force);
  AddThreadsOption(*command, args->threads);
  command->callback([args] { RunConvert(*args); });
}

} // namespace tfad::cli
