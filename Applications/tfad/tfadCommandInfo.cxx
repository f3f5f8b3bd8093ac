#include "tfadCommands.h"
#include "tfadTransferOutput.h"
#include "tfadDicomSeriesReader.h"
#include "tfadProgressBar.h"
#include "tfadSidecarLocation.h"
#include "tfadSidecarReader.h"
#include "tfadTFADImageIO.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace tfad::cli
{
namespace
{
struct InfoArguments
{
  std::string input;
  std::string series;
  bool        strict = false;
  bool        json = false;
  unsigned    threads = 0;
};

std::string
Triple(const glm::dvec3 & v, int precision = 4)
{
  std::ostringstream text;
  text << std::setprecision(precision) << v[0] << ", " << v[1] << ", " << v[2];
  return text.str();
}

std::string
Optional(const std::optional<double> & value, const std::string & unit = "")
{
  if (!value)
  {
    return "none";
  }
  std::ostringstream text;
  text << *value << unit;
  return text.str();
}

/** The series `info` describes, read as `tfad convert` would read it. */
DicomSeries
ReadDescribedSeries(const InfoArguments & args)
{
  UseThreads(args.threads);
  DicomReadOptions options;
  options.seriesUID = args.series;
  options.strict = args.strict;
  options.minimumSlices = 1;
  ProgressBar progress("reading series");
  options.progress = progress.Callback();
  return ReadDicomSeries(args.input, options);
}

/** A deviation from uniform spacing as a reader wants it: rounding noise (1e-14 mm) is 0. */
std::string
Millimetres(double value)
{
  std::ostringstream text;
  text << std::setprecision(4) << (std::abs(value) < 5e-5 ? 0.0 : value) << " mm";
  return text.str();
}

void
PrintDicomInfo(const InfoArguments & args, const DirectoryScan & scan, const DicomSeries & series)
{
  std::cout << args.input << ": " << scan.filesSeen << " file(s), " << scan.series.size() << " image series\n";
  for (const std::string & note : scan.notes)
  {
    std::cout << "  note: " << note << '\n';
  }
  for (const SeriesEntry & entry : scan.series)
  {
    const SliceHeader & first = entry.slices.front();
    std::cout << "  series " << entry.seriesInstanceUID << ": " << entry.slices.size() << " slice(s) of "
              << first.columns << "x" << first.rows << ", " << (first.modality.empty() ? "?" : first.modality)
              << (first.seriesDescription.empty() ? "" : ", \"" + first.seriesDescription + "\"") << '\n';
  }
  const SeriesMetadata &   meta = series.metadata;
  const StoredValueEncoding & e = meta.encoding;
  const SliceStackGeometry & stack = series.stack;
  const ImageGeometry      g = GeometryOf(*series.image);
  for (const std::string & note : series.notes)
  {
    if (note.find("choose another with --series") != std::string::npos)
    {
      std::cout << "note: " << note << '\n';
    }
  }
  for (const std::string & warning : series.warnings)
  {
    std::cout << "warning: " << warning << '\n';
  }

  std::cout << "Series " << meta.seriesInstanceUID << '\n'
            << "  Study UID:            " << meta.studyInstanceUID << '\n'
            << "  Modality:             " << meta.modality << '\n'
            << "  Description:          " << meta.seriesDescription << '\n'
            << "  Files:                " << meta.fileCount << '\n'
            << "  Dimensions:           " << g.size[0] << " x " << g.size[1] << " x " << g.size[2]
            << (series.resampled ? " (after resampling)" : "") << '\n'
            << "  Spacing (mm):         " << Triple(g.spacing) << '\n'
            << "  Origin (mm):          " << Triple(g.origin) << '\n'
            << "  Row direction:        " << Triple(g.axes[0]) << '\n'
            << "  Column direction:     " << Triple(g.axes[1]) << '\n'
            << "  Slice normal:         " << Triple(g.axes[2]) << '\n'
            << "  Gantry tilt:          " << std::fixed << std::setprecision(2) << stack.tiltDegrees
            << " deg measured from positions (GantryDetectorTilt tag: " << Optional(meta.gantryTiltTag, " deg") << ")\n"
            << std::defaultfloat << std::setprecision(6);
  if (stack.order.size() < 2)
  {
    std::cout << "  Slice spacing:        single slice\n";
  }
  else if (stack.IsUniform())
  {
    std::cout << "  Slice spacing:        uniform, " << stack.sliceSpacing << " mm (largest deviation "
              << Millimetres(stack.largestDeviation) << ")\n";
  }
  else
  {
    std::cout << "  Slice spacing:        " << stack.DescribeSpacing() << '\n';
  }
  std::cout << "  Bits stored:          " << e.bitsStored << " (allocated " << e.bitsAllocated << ", high bit "
            << e.highBit << ")\n"
            << "  Pixel representation: " << (e.isSigned ? "signed (1)" : "unsigned (0)") << '\n'
            << "  Rescale:              slope " << e.rescaleSlope << ", intercept " << e.rescaleIntercept
            << (e.rescaleType.empty() ? "" : " (" + e.rescaleType + ")") << '\n'
            << "  Padding value:        "
            << (e.paddingValue ? std::to_string(*e.paddingValue) + " (stored)" : std::string("none")) << '\n'
            << "  Stored value range:   " << series.minimumValue << " .. " << series.maximumValue << " (modality "
            << e.rescaleSlope * series.minimumValue + e.rescaleIntercept << " .. "
            << e.rescaleSlope * series.maximumValue + e.rescaleIntercept << ")\n"
            << "  Window:               centre " << Optional(meta.windowCenter) << ", width "
            << Optional(meta.windowWidth) << '\n';
}

/** "L8 drops 5, 2, 0 bits; L16 drops 6, 3, 0 bits (coarse, fine, exact)". */
std::string
LayerShiftsText(const LayerShifts & shifts)
{
  if (shifts == kNoLayerShifts)
  {
    return "none (L8 and L16 exact in one layer)";
  }
  std::string text;
  for (std::size_t part = 3; part < kReadLevelCount; ++part)
  {
    text += (part == 3 ? "" : "; ") + LevelName(LevelOfPart(part)) + " drops ";
    for (std::size_t layer = 0; layer < kPrecisionCount; ++layer)
    {
      text += (layer ? ", " : "") + std::to_string(ShiftAfter(shifts, part, layer));
    }
    text += " bits";
  }
  return text + " (coarse, fine, exact)";
}

/** A level's bytes summed over blocks, by precision layer (one layer for L1, L2, L4). */
using LayerBytes = std::array<std::uint64_t, kPrecisionCount>;

std::vector<LayerBytes>
BytesPerReadLevel(const SidecarReader & reader)
{
  std::vector<LayerBytes> bytes(kReadLevelCount);
  for (std::size_t b = 0; b < reader.Header().blockCount; ++b)
    for (std::size_t s = 0; s < kSegmentCount; ++s)
    {
      bytes[kSegments[s].part][kSegments[s].layer] += reader.SegmentLength(b, s);
    }
  return bytes;
}

double
ConstantFraction(const SidecarReader & reader)
{
  const auto & meta = reader.Metadata();
  return double(std::count_if(meta.begin(), meta.end(), [](const BlockMetadata & m) { return m.IsConstant(); })) /
         double(reader.Header().blockCount);
}

std::uint64_t
Sum(const LayerBytes & layers)
{
  return layers[0] + layers[1] + layers[2];
}

void
PrintSidecarInfo(const SidecarReader & reader, const std::string & path)
{
  const sidecar::Header &     h = reader.Header();
  const ImageGeometry &       g = h.geometry;
  const StoredValueEncoding & e = h.encoding;
  const std::uint64_t         voxels = g.VoxelCount();
  const std::uint64_t         fileBytes = reader.MetadataBytes() + reader.DataBytes();
  std::cout << path << ": TFAD sidecar, format version " << h.version << '\n'
            << "  Series UID:           " << h.seriesInstanceUID << '\n'
            << "  Modality:             " << h.modality << '\n'
            << "  Dimensions:           " << g.size[0] << " x " << g.size[1] << " x " << g.size[2] << '\n'
            << "  Spacing (mm):         " << Triple(g.spacing) << '\n'
            << "  Origin (mm):          " << Triple(g.origin) << '\n'
            << "  Row direction:        " << Triple(g.axes[0]) << '\n'
            << "  Column direction:     " << Triple(g.axes[1]) << '\n'
            << "  Slice normal:         " << Triple(g.axes[2]) << '\n'
            << "  Stored values:        int16, " << e.bitsStored << " bits stored, "
            << (e.isSigned ? "signed" : "unsigned") << '\n'
            << "  Rescale:              slope " << e.rescaleSlope << ", intercept " << e.rescaleIntercept
            << (e.rescaleType.empty() ? "" : " (" + e.rescaleType + ")") << '\n'
            << "  Padding value:        "
            << (e.paddingValue ? std::to_string(*e.paddingValue) + " (stored)" : std::string("none")) << '\n'
            << "  Fingerprint:          CRC-32C " << std::hex << h.fingerprint << std::dec << " of the stored voxels\n"
            << "  Grid:                 "
            << (h.resampled ? "resampled from the source's slices (tilt or uneven spacing)" : "the source's slices as stored")
            << '\n'
            << "  Source attributes:    "
            << (reader.SourceAttributes().empty()
                  ? std::string("none (not from DICOM, or an older tfad)")
                  : std::to_string(reader.SourceAttributes().size()) +
                      " bytes of patient, study and series attributes (" +
                      std::to_string(h.attributes.storedLength) + " stored, not counted in the ratios)")
            << '\n'
            << "  Quantization:         ";
  if (h.IsLossless())
  {
    std::cout << "none (lossless)\n";
  }
  else
  {
    std::cout << "WQ steps " << h.quantization[1] << "," << h.quantization[2] << "," << h.quantization[3] << ","
              << h.quantization[4] << " for L2, L4, L8, L16 (lossy)\n";
  }
  std::cout << std::fixed << std::setprecision(1) << "  Blocks:               " << h.blockCount << " ("
            << reader.Grid().BlockCounts()[0] << " x " << reader.Grid().BlockCounts()[1] << " x "
            << reader.Grid().BlockCounts()[2] << "), " << 100.0 * ConstantFraction(reader)
            << "% constant\n"
            << std::setprecision(3) << "  Ratio:                " << RatioAgainstTwelveBits(voxels, fileBytes)
            << ":1 against 12 bits per voxel (" << fileBytes << " bytes; data alone "
            << RatioAgainstTwelveBits(voxels, reader.DataBytes()) << ":1)\n"
            << "  Precision layers:     " << LayerShiftsText(h.layerShifts) << '\n'
            << "  Meta-data:            " << reader.MetadataBytes() << " bytes (header, tables, index, block meta-data)\n"
            << "  Bytes per level, summed over blocks (and the ratio of reading every block at that level):\n";
  const std::vector<LayerBytes> levelBytes = BytesPerReadLevel(reader);
  std::uint64_t                 cumulative = 0;
  for (const Level level : kReadLevels)
  {
    const std::size_t   part = PartIndex(level);
    const LayerBytes &  layers = levelBytes[part];
    const std::uint64_t bytes = Sum(layers);
    cumulative += bytes;
    std::cout << "    " << std::left << std::setw(3) << LevelName(level) << std::right << " " << std::setw(10) << bytes
              << " bytes  (" << RatioAgainstTwelveBits(voxels, reader.MetadataBytes() + cumulative) << ":1 up to "
              << LevelName(level) << ")";
    if (IsLayered(part))
    {
      std::cout << ", by precision layer " << layers[0] << " + " << layers[1] << " + " << layers[2];
    }
    std::cout << '\n';
  }
  std::cout << std::defaultfloat << std::setprecision(6);
}

using Json = nlohmann::ordered_json;

Json
Vector(const glm::dvec3 & v)
{
  return Json::array({ v[0], v[1], v[2] });
}

template <typename T>
Json
OrNull(const std::optional<T> & value)
{
  return value ? Json(*value) : Json();
}

Json
GeometryJson(const ImageGeometry & g)
{
  return { { "size", { g.size[0], g.size[1], g.size[2] } },
           { "spacing", Vector(g.spacing) },
           { "origin", Vector(g.origin) },
           { "axes", { Vector(g.axes[0]), Vector(g.axes[1]), Vector(g.axes[2]) } } };
}

Json
EncodingJson(const StoredValueEncoding & e)
{
  return { { "bitsStored", e.bitsStored },     { "bitsAllocated", e.bitsAllocated },
           { "highBit", e.highBit },           { "signed", e.isSigned },
           { "rescaleSlope", e.rescaleSlope }, { "rescaleIntercept", e.rescaleIntercept },
           { "rescaleType", e.rescaleType },   { "paddingValue", OrNull(e.paddingValue) } };
}

Json
DicomInfoJson(const DirectoryScan & scan, const DicomSeries & series)
{
  Json found = Json::array();
  for (const SeriesEntry & entry : scan.series)
  {
    const SliceHeader & first = entry.slices.front();
    found.push_back({ { "seriesInstanceUID", entry.seriesInstanceUID },
                      { "slices", entry.slices.size() },
                      { "columns", first.columns },
                      { "rows", first.rows },
                      { "modality", first.modality },
                      { "description", first.seriesDescription } });
  }
  const SeriesMetadata &      meta = series.metadata;
  const SliceStackGeometry &  stack = series.stack;
  const StoredValueEncoding & e = meta.encoding;
  const bool                  single = stack.order.size() < 2;
  Json                        spacing = { { "uniform", single || stack.IsUniform() } };
  if (!single)
  {
    spacing["step"] = stack.sliceSpacing;
    spacing["largestDeviation"] = stack.largestDeviation;
    spacing["description"] = stack.IsUniform() ? "" : stack.DescribeSpacing();
  }
  return { { "schema", "tfad-info/1" },
           { "kind", "dicom" },
           { "path", scan.path },
           { "filesSeen", scan.filesSeen },
           { "series", found },
           { "notes", scan.notes },
           { "described",
             { { "seriesInstanceUID", meta.seriesInstanceUID },
               { "studyInstanceUID", meta.studyInstanceUID },
               { "modality", meta.modality },
               { "description", meta.seriesDescription },
               { "files", meta.fileCount },
               { "geometry", GeometryJson(series.geometry) },
               { "resampled", series.resampled },
               { "gantryTilt", { { "measuredDegrees", stack.tiltDegrees }, { "tagDegrees", OrNull(meta.gantryTiltTag) } } },
               { "sliceSpacing", spacing },
               { "encoding", EncodingJson(e) },
               { "storedRange", { series.minimumValue, series.maximumValue } },
               { "window", { { "center", OrNull(meta.windowCenter) }, { "width", OrNull(meta.windowWidth) } } },
               { "notes", series.notes },
               { "warnings", series.warnings } } } };
}

Json
SidecarInfoJson(const SidecarReader & reader, const std::string & path)
{
  const sidecar::Header &       h = reader.Header();
  const std::uint64_t           voxels = h.geometry.VoxelCount();
  const std::uint64_t           fileBytes = reader.MetadataBytes() + reader.DataBytes();
  const std::vector<LayerBytes> levelBytes = BytesPerReadLevel(reader);
  Json                          levels = Json::array();
  std::uint64_t                 cumulative = 0;
  for (const Level level : kReadLevels)
  {
    const LayerBytes & layers = levelBytes[PartIndex(level)];
    cumulative += Sum(layers);
    levels.push_back({ { "level", LevelName(level) },
                       { "bytes", Sum(layers) },
                       { "layerBytes", IsLayered(PartIndex(level)) ? Json(layers) : Json() },
                       { "ratioUpTo", RatioAgainstTwelveBits(voxels, reader.MetadataBytes() + cumulative) } });
  }
  Json shifts;
  if (!(h.layerShifts == kNoLayerShifts))
  {
    shifts = { { "L8", h.layerShifts[0] }, { "L16", h.layerShifts[1] } };
  }
  std::ostringstream fingerprint;
  fingerprint << std::hex << std::setw(8) << std::setfill('0') << h.fingerprint;
  return { { "schema", "tfad-info/1" },
           { "kind", "sidecar" },
           { "path", path },
           { "formatVersion", h.version },
           { "seriesInstanceUID", h.seriesInstanceUID },
           { "modality", h.modality },
           { "geometry", GeometryJson(h.geometry) },
           { "encoding", EncodingJson(h.encoding) },
           { "fingerprintCrc32c", fingerprint.str() },
           { "resampled", h.resampled },
           { "sourceAttributeBytes", reader.SourceAttributes().size() },
           { "lossless", h.IsLossless() },
           { "quantization", h.IsLossless() ? Json() : Json(h.quantization) },
           { "blocks", { { "count", h.blockCount }, { "grid", reader.Grid().BlockCounts() }, { "constantFraction", ConstantFraction(reader) } } },
           { "bytes", { { "file", fileBytes }, { "metadata", reader.MetadataBytes() }, { "data", reader.DataBytes() } } },
           { "ratio", { { "file", RatioAgainstTwelveBits(voxels, fileBytes) }, { "data", RatioAgainstTwelveBits(voxels, reader.DataBytes()) } } },
           { "layerShifts", shifts },
           { "levels", levels } };
}

void
RunInfo(const InfoArguments & args)
{
  if (TFADImageIO::New()->CanReadFile(args.input.c_str()))
  {
    const SidecarReader reader(OpenSidecarSource(args.input));
    if (args.json)
    {
      Json info = SidecarInfoJson(reader, RedactedLocation(args.input));
      info["transfer"] = TransferJson(reader);
      std::cout << info.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    }
    else
    {
      PrintSidecarInfo(reader, RedactedLocation(args.input));
      PrintTransfer(std::cout, reader);
    }
    return;
  }
  const DirectoryScan scan = ScanDicomPath(args.input);
  const DicomSeries   series = ReadDescribedSeries(args);
  if (args.json)
  {
    std::cout << DicomInfoJson(scan, series).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
  }
  else
  {
    PrintDicomInfo(args, scan, series);
  }
}
} // namespace

void
RegisterInfoCommand(CLI::App & app)
{
  auto   args = std::make_shared<InfoArguments>();
  auto * command = app.add_subcommand("info", "Describe a DICOM series (folder or file) or a .tfad sidecar");
  command->add_option("input", args->input, "DICOM folder or file, or a .tfad sidecar")->required();
  command->add_option("--series", args->series, "SeriesInstanceUID to describe (default: the most slices)");
  command->add_flag("--strict", args->strict, "Refuse non-uniform slice spacing instead of resampling");
  command->add_flag("--json", args->json, "Print the description as JSON (docs/JsonOutput.md) instead of text");
  AddThreadsOption(*command, args->threads);
  command->callback([args] { RunInfo(*args); });
}

} // namespace tfad::cli
