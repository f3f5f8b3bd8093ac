#include "tfadDicomVolumeReader.h"
#include "tfadDicomError.h"

#include "tfadDicomSourceAttributes.h"
#include "tfadMemoryLimit.h"
#include "tfadParallel.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcostrmb.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <gdcmImageReader.h>
#include <gdcmTrace.h>
#include <gdcmVersion.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace tfad
{
namespace
{
std::string
FileName(const SliceHeader & slice)
{
  return std::filesystem::path(slice.path).filename().string();
}

[[noreturn]] void
Fail(DicomErrorCode code, const std::string & where, const std::string & what)
{
  throw DicomError(code, where + ": " + what);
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
      Fail(DicomErrorCode::Unsupported, where, "colour images are not supported (SamplesPerPixel " + std::to_string(s.samplesPerPixel) + ", " +
                    s.photometricInterpretation + ")");
    }
    if (s.numberOfFrames > 1)
    {
      Fail(DicomErrorCode::Unsupported, where, "multi-frame images are not supported (" + std::to_string(s.numberOfFrames) + " frames)");
    }
    if (s.rows == 0 || s.columns == 0)
    {
      Fail(DicomErrorCode::BadAttribute, where, "the image has no rows or columns");
    }
    if (s.encoding.bitsAllocated != 8 && s.encoding.bitsAllocated != 16)
    {
      Fail(DicomErrorCode::Unsupported, where, "BitsAllocated " + std::to_string(s.encoding.bitsAllocated) +
                    " is not supported (8 or 16; stored values must fit in int16)");
    }
    const StoredValueEncoding & e = s.encoding;
    if (!(e.bitsStored >= 1 && e.bitsStored <= e.bitsAllocated && e.highBit + 1 >= e.bitsStored &&
          e.highBit < e.bitsAllocated))
    {
      Fail(DicomErrorCode::BadAttribute, where, "Bits Stored " + std::to_string(e.bitsStored) + " and High Bit " + std::to_string(e.highBit) +
                    " do not fit in Bits Allocated " + std::to_string(e.bitsAllocated));
    }
    if (s.rows != first.rows || s.columns != first.columns)
    {
      Fail(DicomErrorCode::InconsistentSeries, path, "slices of conflicting sizes in series " + series.seriesInstanceUID + ": " +
                   std::to_string(first.columns) + "x" + std::to_string(first.rows) + " in " + FileName(first) +
                   ", " + std::to_string(s.columns) + "x" + std::to_string(s.rows) + " in " + FileName(s));
    }
    if (s.encoding.rescaleSlope != first.encoding.rescaleSlope ||
        s.encoding.rescaleIntercept != first.encoding.rescaleIntercept)
    {
      Fail(DicomErrorCode::Unsupported, path, "rescale slope/intercept differ between " + FileName(first) + " and " + FileName(s) +
                   "; per-slice rescale is not supported");
    }
    if (series.slices.size() > 1)
    {
      if (!s.imagePosition || !s.imageOrientation)
      {
        Fail(DicomErrorCode::BadAttribute, where, "no ImagePositionPatient/ImageOrientationPatient: slices cannot be placed");
      }
      for (std::size_t n = 0; n < 6; ++n)
      {
        if (std::abs((*s.imageOrientation)[n] - (*first.imageOrientation)[n]) > 1e-4)
        {
          Fail(DicomErrorCode::InconsistentSeries, path, "slices of different orientations in one series (" + FileName(first) + ", " + FileName(s) + ")");
        }
      }
    }
  }
  if (const std::string problem = RescaleProblem(first.encoding); !problem.empty())
  {
    Fail(DicomErrorCode::BadAttribute, first.path, problem);
  }
  if (series.slices.size() < options.minimumSlices)
  {
    Fail(DicomErrorCode::InconsistentSeries, path, "series " + series.seriesInstanceUID + " has " + std::to_string(series.slices.size()) +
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

/** \brief What the instance numbers say about slices missing where positions cannot tell.
 *
 * A slice missing inside the stack shows in the positions (a spacing step, reported as such);
 * one missing at either end does not. Instance numbers show it when they start above 1, or leave
 * gaps while the positions are evenly spaced. Slices missing after the last instance number, with
 * numbering from 1 and no gap, cannot be detected.
 */
std::optional<std::string>
InstanceNumberWarning(const SeriesEntry & series, bool evenlySpaced)
{
  std::vector<int> numbers;
  for (const SliceHeader & s : series.slices)
  {
    if (s.instanceNumber <= 0)
    {
      return std::nullopt; // not numbered: nothing to go by
    }
    numbers.push_back(s.instanceNumber);
  }
  std::sort(numbers.begin(), numbers.end());
  if (std::adjacent_find(numbers.begin(), numbers.end()) != numbers.end())
  {
    return std::nullopt; // numbered per acquisition, not per slice: nothing to go by
  }
  const long span = long(numbers.back()) - long(numbers.front()) + 1;
  const bool gaps = evenlySpaced && span > long(numbers.size());
  if (numbers.front() == 1 && !gaps)
  {
    return std::nullopt;
  }
  std::string text = "instance numbers run from " + std::to_string(numbers.front()) + " to " +
                     std::to_string(numbers.back()) + " over " + std::to_string(numbers.size()) + " slices";
  if (gaps)
  {
    text += ": " + std::to_string(span - long(numbers.size())) + " numbers are missing";
  }
  if (numbers.front() > 1)
  {
    text += gaps ? ", and " : ": ";
    text += "slices before number " + std::to_string(numbers.front()) + " may be missing";
  }
  return text + " (an incompletely copied or written series?)";
}

/** Stored values from the raw pixel cells of one slice: shifted down to High Bit, masked to Bits
 *  Stored (vendors leave junk, overlays, above it) and sign-extended when signed. */
template <typename TCell>
void
StoredFromCells(const TCell * cells, std::size_t count, const StoredValueEncoding & encoding, std::int16_t * out,
                int & low, int & high)
{
  const int      shift = encoding.highBit + 1 - encoding.bitsStored;
  const unsigned mask = (1u << encoding.bitsStored) - 1u, sign = 1u << (encoding.bitsStored - 1);
  int            lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
  for (std::size_t n = 0; n < count; ++n)
  {
    const unsigned bits = (unsigned(cells[n]) >> shift) & mask;
    const int      value = encoding.isSigned && (bits & sign) ? int(bits) - int(mask) - 1 : int(bits);
    lo = std::min(lo, value);
    hi = std::max(hi, value);
    out[n] = static_cast<std::int16_t>(value);
  }
  low = lo;
  high = hi;
}

/** Cells of native little-endian 16-bit pixel data with bits set outside Bits Stored: neither
 *  zero nor (signed) the sign extension, the two that writers use. Counted from the file's
 *  bytes: GDCM clears those bits as it decodes. */
std::size_t
CountOutsideBitsStored(const char * bytes, std::size_t cells, const StoredValueEncoding & encoding)
{
  const unsigned shift = unsigned(encoding.highBit + 1 - encoding.bitsStored);
  const unsigned kept = ((1u << encoding.bitsStored) - 1u) << shift;
  const unsigned above = 0xFFFFu & ~((2u << encoding.highBit) - 1u);
  const unsigned sign = 1u << encoding.highBit;
  std::size_t    outside = 0;
  for (std::size_t n = 0; n < cells; ++n)
  {
    const unsigned cell = unsigned(std::uint8_t(bytes[2 * n])) | unsigned(std::uint8_t(bytes[2 * n + 1])) << 8;
    const unsigned extra = cell & ~kept;
    outside += extra != 0 && !(encoding.isSigned && (cell & sign) && extra == above);
  }
  return outside;
}

/** \brief Reads the slices' stored values in stack order straight into `voxels`, slices in parallel.
 *
 * Through GDCM's image reader, which decodes every transfer syntax GDCM knows, without a
 * float or modality-valued intermediate. Pixel data shorter than rows x columns x Bits
 * Allocated is refused, naming the file, before anything is decoded. Returns the range.
 */
/** \brief One slice as a minimal, well-formed DICOM stream for GDCM to decode: its pixel data
 *  and the pixel module's attributes, re-encoded by DCMTK from values already validated.
 *
 * Debian's GDCM is built with assertions and aborts on attributes it interprets with an
 * unexpected VR or on a damaged meta group (found by tfadFuzzDicomFolder); given only these,
 * it sees nothing a file could have damaged but the pixel data, which it decodes with checks.
 */
std::string
PixelStream(const SliceHeader & slice)
{
  DcmFileFormat source;
  if (const OFCondition loaded = source.loadFile(slice.path.c_str()); loaded.bad())
  {
    Fail(DicomErrorCode::Damaged, slice.path, std::string("cannot read the pixel data (") + loaded.text() + ")");
  }
  DcmDataset &           in = *source.getDataset();
  const E_TransferSyntax syntax = in.getOriginalXfer();
  DcmElement *           pixels = nullptr;
  if (in.findAndGetElement(DCM_PixelData, pixels).bad() || pixels == nullptr)
  {
    Fail(DicomErrorCode::Damaged, slice.path, "no pixel data");
  }
  DcmFileFormat               minimal;
  DcmDataset &                out = *minimal.getDataset();
  const StoredValueEncoding & e = slice.encoding;
  out.putAndInsertString(DCM_SOPClassUID, UID_CTImageStorage);
  out.putAndInsertString(DCM_SOPInstanceUID, "1.2.3");
  out.putAndInsertUint16(DCM_SamplesPerPixel, 1);
  out.putAndInsertString(DCM_PhotometricInterpretation, "MONOCHROME2");
  out.putAndInsertUint16(DCM_Rows, Uint16(slice.rows));
  out.putAndInsertUint16(DCM_Columns, Uint16(slice.columns));
  out.putAndInsertUint16(DCM_BitsAllocated, Uint16(e.bitsAllocated));
  out.putAndInsertUint16(DCM_BitsStored, Uint16(e.bitsStored));
  out.putAndInsertUint16(DCM_HighBit, Uint16(e.highBit));
  out.putAndInsertUint16(DCM_PixelRepresentation, e.isSigned ? 1 : 0);
  out.insert(static_cast<DcmElement *>(pixels->clone()), true);
  std::string             bytes;
  std::vector<char>       buffer(1 << 20);
  DcmOutputBufferStream   stream(buffer.data(), offile_off_t(buffer.size()));
  OFCondition             written;
  minimal.transferInit();
  do
  {
    written = minimal.write(stream, syntax, EET_ExplicitLength, nullptr);
    void *       data = nullptr;
    offile_off_t length = 0;
    stream.flushBuffer(data, length);
    bytes.append(static_cast<const char *>(data), std::size_t(length));
  } while (written == EC_StreamNotifyClient);
  minimal.transferEnd();
  if (written.bad())
  {
    Fail(DicomErrorCode::Damaged, slice.path, std::string("cannot re-encode the pixel data (") + written.text() + ")");
  }
  return bytes;
}

struct StoredPixelSummary
{
  int         low = 0, high = 0;
  std::size_t outsideBitsStored = 0; ///< voxels with bits set above High Bit or below the stored bits
};

/** One slice's pixels decoded by GDCM into stored values at `out`; its value range, and how many
 *  of its cells have bits set outside Bits Stored. */
std::size_t
ReadSlicePixels(const SliceHeader & slice, const SliceStackGeometry & stack, std::int16_t * out, int & low, int & high)
{
  const std::size_t pixels = stack.columns * stack.rows;
  std::size_t       outside = 0;
  const StoredValueEncoding & encoding = slice.encoding;
  std::istringstream          stream(PixelStream(slice));
  gdcm::ImageReader           reader;
  reader.SetStream(stream);
  if (!reader.Read())
  {
    Fail(DicomErrorCode::Damaged, slice.path, "cannot read the pixel data (GDCM cannot parse the file or its pixel encoding)");
  }
  const gdcm::Image &       image = reader.GetImage();
  const gdcm::PixelFormat & format = image.GetPixelFormat();
  if (image.GetDimension(0) != stack.columns || image.GetDimension(1) != stack.rows ||
      format.GetSamplesPerPixel() != 1 || int(format.GetBitsAllocated()) != encoding.bitsAllocated)
  {
    Fail(DicomErrorCode::Damaged, slice.path, "the pixel data does not match the header (" + std::to_string(image.GetDimension(0)) + "x" +
                       std::to_string(image.GetDimension(1)) + ", " + std::to_string(format.GetBitsAllocated()) +
                       " bits allocated)");
  }
  const std::size_t bytes = pixels * std::size_t(encoding.bitsAllocated / 8);
  if (image.GetBufferLength() != bytes)
  {
    Fail(DicomErrorCode::Damaged, slice.path, "GDCM decodes " + std::to_string(image.GetBufferLength()) + " bytes of pixel data; " +
                       std::to_string(bytes) + " expected");
  }
  if (const gdcm::ByteValue * native = image.GetDataElement().GetByteValue(); native && native->GetLength() < bytes)
  {
    Fail(DicomErrorCode::Damaged, slice.path, "the pixel data holds " + std::to_string(native->GetLength()) + " bytes; rows x columns x bits allocated need " +
                       std::to_string(bytes) + " (a truncated file?)");
  }
  const gdcm::TransferSyntax & syntax = image.GetTransferSyntax();
  if (const gdcm::ByteValue * native = image.GetDataElement().GetByteValue();
      native && encoding.bitsAllocated == 16 && encoding.bitsStored < 16 &&
      (syntax == gdcm::TransferSyntax::ImplicitVRLittleEndian || syntax == gdcm::TransferSyntax::ExplicitVRLittleEndian))
  {
    outside = CountOutsideBitsStored(native->GetPointer(), pixels, encoding);
  }
  if (encoding.bitsAllocated == 16)
  {
    // Decoded in place: the raw cells are as wide as the stored values they become.
    if (!image.GetBuffer(reinterpret_cast<char *>(out)))
    {
      Fail(DicomErrorCode::Damaged, slice.path, "cannot decode the pixel data");
    }
    StoredFromCells(reinterpret_cast<const std::uint16_t *>(out), pixels, encoding, out, low, high);
  }
  else
  {
    std::vector<std::uint8_t> cells(bytes);
    if (!image.GetBuffer(reinterpret_cast<char *>(cells.data())))
    {
      Fail(DicomErrorCode::Damaged, slice.path, "cannot decode the pixel data");
    }
    StoredFromCells(cells.data(), pixels, encoding, out, low, high);
  }
  return outside;
}

StoredPixelSummary
ReadStoredPixels(const SeriesEntry & series, const SliceStackGeometry & stack, std::int16_t * voxels,
                 const DicomReadOptions & options)
{
  // GDCM's complaints about vendors' private tags are noise to our users; real problems throw.
  gdcm::Trace::WarningOff();
  gdcm::Trace::DebugOff();
  const std::size_t        pixels = stack.columns * stack.rows;
  std::vector<int>         lows(stack.order.size()), highs(stack.order.size());
  std::vector<std::size_t> outside(stack.order.size());
  std::atomic<std::size_t> done{ 0 };
  std::mutex               progressMutex;
  ParallelFor(0, stack.order.size(), [&](std::size_t k) {
    outside[k] = ReadSlicePixels(series.slices[stack.order[k]], stack, voxels + k * pixels, lows[k], highs[k]);
    const std::size_t finished = ++done;
    if (options.progress)
    {
      std::lock_guard<std::mutex> lock(progressMutex);
      options.progress(double(finished) / double(stack.order.size()));
    }
  });
  const int low = *std::min_element(lows.begin(), lows.end()), high = *std::max_element(highs.begin(), highs.end());
  if (high > std::numeric_limits<std::int16_t>::max())
  {
    Fail(DicomErrorCode::Unsupported, series.slices.front().path, "stored values range from " + std::to_string(low) + " to " + std::to_string(high) +
                                       ", which int16 cannot hold; not supported");
  }
  return { low, high, std::accumulate(outside.begin(), outside.end(), std::size_t{ 0 }) };
}

/** The warning for bits outside Bits Stored, which DICOM says to ignore (overlays, vendor junk). */
void
NoteBitsOutsideBitsStored(const StoredPixelSummary & summary, const StoredValueEncoding & encoding,
                          std::vector<std::string> & warnings)
{
  if (summary.outsideBitsStored > 0)
  {
    warnings.push_back(std::to_string(summary.outsideBitsStored) + " voxels have bits set outside Bits Stored (" +
                       std::to_string(encoding.bitsStored) + " bits, High Bit " + std::to_string(encoding.highBit) +
                       "): ignored as DICOM requires (overlay planes or vendor data in the unused bits)");
  }
}
} // namespace

namespace
{
/** The series' description, from its first slice. */
SeriesMetadata
MetadataOf(const SeriesEntry & series)
{
  SeriesMetadata      meta;
  const SliceHeader & first = series.slices.front();
  meta.seriesInstanceUID = series.seriesInstanceUID;
  meta.studyInstanceUID = first.studyInstanceUID;
  meta.seriesDescription = first.seriesDescription;
  meta.modality = first.modality;
  meta.encoding = first.encoding;
  meta.windowCenter = first.windowCenter;
  meta.windowWidth = first.windowWidth;
  meta.gantryTiltTag = first.gantryTiltTag;
  meta.fileCount = series.slices.size();

  return meta;
}

/** A tilted or unevenly spaced stack resampled onto the orthogonal grid of its slice planes, into `result`. */
void
ReadResampled(const std::string & path, const SeriesEntry & series, const DicomReadOptions & options,
              const VolumeAllocator & allocate, DicomVolume & result)
{
  const SliceStackGeometry & stack = result.stack;
  SeriesMetadata &           meta = result.metadata;
  // Resampled from the slices as read: the one case that holds the volume twice.
  std::vector<std::int16_t> stored(
    RequireMemory({ stack.columns, stack.rows, stack.order.size(), sizeof(std::int16_t) }, path + ": the slices") /
    sizeof(std::int16_t));
  const StoredPixelSummary summary = ReadStoredPixels(series, stack, stored.data(), options);
  result.minimumValue = summary.low;
  result.maximumValue = summary.high;
  NoteBitsOutsideBitsStored(summary, meta.encoding, result.warnings);
  std::vector<const std::int16_t *> slices;
  for (std::size_t k = 0; k < stack.order.size(); ++k)
  {
    slices.push_back(stored.data() + k * stack.columns * stack.rows);
  }
  const auto fill = static_cast<std::int16_t>(meta.encoding.paddingValue.value_or(result.minimumValue));
  Volume<std::int16_t> resampled;
  try
  {
    const auto padding = meta.encoding.paddingValue ? std::optional<std::int16_t>(std::int16_t(*meta.encoding.paddingValue))
                                                    : std::nullopt;
    resampled = ResampleSliceStack(stack, slices, fill, padding);
  }
  catch (const DicomError & e)
  {
    throw e.In(path);
  }
  std::vector<std::int16_t>().swap(stored); // hold the volume twice, not three times
  result.geometry = resampled.geometry;
  std::copy(resampled.voxels.begin(), resampled.voxels.end(), allocate(result.geometry));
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
} // namespace

DicomVolume
ReadDicomVolume(const std::string & path, const DicomReadOptions & options, const VolumeAllocator & allocate)
{
  DicomVolume         result;
  const DirectoryScan scan = ScanDicomPath(path);
  std::string         choice;
  const SeriesEntry & series = SelectSeries(scan, options.seriesUID, choice);
  result.notes = scan.notes;
  if (!choice.empty())
  {
    result.notes.push_back(choice);
  }
  Validate(series, path, options);
  result.metadata = MetadataOf(series);
  SeriesMetadata & meta = result.metadata;
  try
  {
    result.stack = Analyze(series);
  }
  catch (const DicomError & e)
  {
    throw e.In(path);
  }
  const SliceStackGeometry & stack = result.stack;
  std::vector<std::string>   instanceUIDs;
  for (const std::size_t k : stack.order)
  {
    instanceUIDs.push_back(series.slices[k].sopInstanceUID);
  }
  meta.sourceAttributes = CaptureSourceAttributes(series.slices.front().path, instanceUIDs);
  if (const auto warning = InstanceNumberWarning(series, stack.IsUniform()))
  {
    result.warnings.push_back(*warning);
  }
  if (!stack.IsUniform() && options.strict)
  {
    Fail(DicomErrorCode::InconsistentSeries, path, stack.DescribeSpacing() + "; refused (--strict)");
  }

  if (stack.IsTilted() || !stack.IsUniform())
  {
    ReadResampled(path, series, options, allocate, result);
  }
  else
  {
    result.geometry = stack.NativeGeometry();
    RequireMemory({ result.geometry.size[0], result.geometry.size[1], result.geometry.size[2], sizeof(std::int16_t) },
                  path + ": the volume");
    const StoredPixelSummary summary = ReadStoredPixels(series, stack, allocate(result.geometry), options);
    result.minimumValue = summary.low;
    result.maximumValue = summary.high;
    NoteBitsOutsideBitsStored(summary, meta.encoding, result.warnings);
  }
  return result;
}

std::string
DicomLibraryVersions()
{
  return std::string("DCMTK " OFFIS_DCMTK_VERSION_STRING ", GDCM ") + gdcm::Version::GetVersion();
}

} // namespace tfad
