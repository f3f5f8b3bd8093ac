#include "tfadCommands.h"
#include "tfadTransferOutput.h"
#include "tfadDicomSeriesWriter.h"
#include "tfadImageOutput.h"
#include "tfadParallel.h"
#include "tfadProgressBar.h"
#include "tfadSidecarLocation.h"
#include "tfadSidecarReader.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>

namespace tfad::cli
{
namespace
{
struct DecompressArguments
{
  std::string input;
  std::string output;
  unsigned    level = 16;
  std::string values = "modality";
  bool        force = false;
  unsigned    threads = 0;
};

/** The sidecar's series again, slice by slice: stored values and their tags. */
void
WriteDicomSeries(const SidecarReader & reader, const StoredImage & image, Level level, const std::string & folder)
{
  const sidecar::Header & h = reader.Header();
  SeriesAttributes        attributes;
  attributes.encoding = h.encoding;
  attributes.modality = h.modality.empty() ? "OT" : h.modality;
  // The source's patient, study and frame of reference (kept by tfad compress from DICOM);
  // a sidecar made from an image file has none, and the placeholders stay.
  attributes.patientName = "TFAD^Decompressed";
  attributes.sourceAttributes = reader.SourceAttributes();
  // New instances always get new UIDs; pixels other than the source's are a derived series.
  const bool exact = level == Level::L16 && h.IsLossless();
  if (!exact)
  {
    // A reduced level or a lossy file overshoots the source's stored range at edges (the
    // wavelet's ringing): stored as the int16 values they are.
    attributes.encoding = attributes.encoding.AsInt16();
  }
  if (h.resampled || !exact)
  {
    attributes.derivation = std::string("TFAD ") + (exact ? "lossless" : LevelName(level) + " reconstruction") +
                            (h.resampled ? " of the slices resampled onto an orthogonal grid" : "");
  }
  attributes.seriesDescription = exact ? "TFAD lossless" : "TFAD " + LevelName(level) + " reconstruction";
  attributes.sliceThickness = h.geometry.spacing[2];
  attributes.sliceCount = h.geometry.size[2];
  DicomSeriesWriter writer(folder, attributes);
  const ImageGeometry & g = h.geometry;
  ParallelFor(0, g.size[2], [&](std::size_t k) {
    SliceGrid grid;
    grid.origin = g.PhysicalPoint(0, 0, double(k));
    grid.rowAxis = g.axes[0];
    grid.columnAxis = g.axes[1];
    grid.columnSpacing = g.spacing[0];
    grid.rowSpacing = g.spacing[1];
    grid.columns = g.size[0];
    grid.rows = g.size[1];
    writer.WriteSlice(int(k) + 1, grid, image.GetBufferPointer() + k * g.size[0] * g.size[1]);
  });
  writer.Commit();
}

/** An image file tfad writes, or a folder for a DICOM series: named without an extension or ending in '/'. */
void
RequireKnownOutput(const std::string & output)
{
  const bool folder = output.back() == '/' || std::filesystem::path(output).extension().empty();
  if (!IsWritableImageFile(output) && !folder)
  {
    std::string known;
    for (const std::string & extension : WritableImageExtensions())
    {
      known += (known.empty() ? "" : ", ") + extension;
    }
    throw UsageError(output + ": not a file type tfad writes; give " + known +
                     ", or a folder for a DICOM series (a name without an extension, or ending in /)");
  }
}

void
RunDecompress(const DecompressArguments & args)
{
  UseThreads(args.threads);
  RequireKnownOutput(args.output);
  std::string output = args.output; // "DIR/" is the folder DIR
  while (output.size() > 1 && output.back() == '/')
  {
    output.pop_back();
  }
  const Level         level = LevelOfSide(args.level);
  const SidecarReader reader(OpenSidecarSource(args.input));
  const bool toImageFile = IsWritableImageFile(output);
  if (toImageFile)
  {
    for (const std::string & file : ImageFileOutputs(output))
    {
      RequireFileOutput(file, args.force);
    }
  }
  else
  {
    RequireNewOrEmptyFolder(output);
  }
  const auto          image = MakeStoredImage(reader.Header().geometry, reader.Path());
  {
    ProgressBar progress("decoding at " + LevelName(level));
    reader.DecodeVolume(level, image->GetBufferPointer(), progress.Callback());
  }
  if (toImageFile)
  {
    WriteImageFile(*image, reader.Header().encoding, args.values == "modality", output);
  }
  else
  {
    WriteDicomSeries(reader, *image, level, output);
  }
  std::cout << "wrote " << output << " at " << LevelName(level) << " (read " << reader.BytesRead() << " of "
            << reader.FileBytes() << " bytes)\n";
  PrintTransfer(std::cout, reader);
}
} // namespace

void
RegisterDecompressCommand(CLI::App & app)
{
  auto   args = std::make_shared<DecompressArguments>();
  auto * command = app.add_subcommand("decompress", "Reconstruct a .tfad sidecar as an image file or a DICOM series");
  command->add_option("input", args->input, ".tfad sidecar")->required();
  command->add_option("-o,--output", args->output,
                      "Image file (.nrrd, .mha, .mhd, .nii, .nii.gz), or a new folder for a DICOM series (no extension, or ending in /)")
    ->required();
  command->add_option("--level", args->level, "Level of every block: 16 (full), 8, 4, 2 or 1")
    ->check(CLI::IsMember({ 1u, 2u, 4u, 8u, 16u }));
  command->add_option("--values", args->values, "For image files: modality (default) or stored")
    ->check(CLI::IsMember({ "modality", "stored" }));
  AddForceOption(*command, args->force);
  AddThreadsOption(*command, args->threads);
  command->callback([args] { RunDecompress(*args); });
}

} // namespace tfad::cli
