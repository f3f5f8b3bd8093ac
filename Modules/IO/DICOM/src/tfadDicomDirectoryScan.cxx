#include "tfadDicomDirectoryScan.h"
#include "tfadDicomError.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcmetinf.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/oflog/oflog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace fs = std::filesystem;

namespace tfad
{
namespace
{
std::string
String(DcmItem & ds, const DcmTagKey & tag)
{
  OFString value;
  return ds.findAndGetOFStringArray(tag, value).good() ? std::string(value.c_str()) : std::string();
}

/** A DS or IS value (both are decimal strings). */
std::optional<double>
Decimal(DcmDataset & ds, const DcmTagKey & tag, unsigned long position = 0)
{
  OFString text;
  if (ds.findAndGetOFString(tag, text, position).bad() || text.empty())
  {
    return std::nullopt;
  }
  char *       end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && std::isfinite(value) ? std::optional<double>(value) : std::nullopt;
}

/** A DS value the geometry or the voxel values depend on: absent is nullopt, but a value that is
 *  there and not a finite decimal number ("nan", "1.5abc") is an error, never a default. */
std::optional<double>
CheckedDecimal(DcmDataset & ds, const DcmTagKey & tag, const fs::path & file, unsigned long position = 0)
{
  OFString text;
  if (ds.findAndGetOFString(tag, text, position).bad() || text.empty())
  {
    return std::nullopt;
  }
  std::string trimmed = text.c_str();
  trimmed.erase(0, trimmed.find_first_not_of(' '));
  trimmed.erase(trimmed.find_last_not_of(' ') + 1);
  char *       end = nullptr;
  const double value = std::strtod(trimmed.c_str(), &end);
  if (trimmed.empty() || end != trimmed.c_str() + trimmed.size() || !std::isfinite(value))
  {
    throw DicomError(DicomErrorCode::BadAttribute, file.string() + ": " + DcmTag(tag).getTagName() + " '" + text.c_str() +
                             "' is not a finite decimal number");
  }
  return value;
}

bool
HasDicomMagic(const fs::path & file)
{
  char          magic[4] = {};
  std::ifstream in(file, std::ios::binary);
  in.seekg(128);
  return in.read(magic, 4) && std::string(magic, 4) == "DICM";
}

int
UnsignedShort(DcmDataset & ds, const DcmTagKey & tag, int fallback)
{
  Uint16 value = 0;
  return ds.findAndGetUint16(tag, value).good() ? int(value) : fallback;
}

template <std::size_t N>
std::optional<std::array<double, N>>
Decimals(DcmDataset & ds, const DcmTagKey & tag, const fs::path & file)
{
  std::array<double, N> values{};
  for (std::size_t n = 0; n < N; ++n)
  {
    const auto value = CheckedDecimal(ds, tag, file, n);
    if (!value)
    {
      return std::nullopt;
    }
    values[n] = *value;
  }
  return values;
}

/** \brief What is wrong with a Part 10 file's meta information group, or empty.
 *
 * PS3.10 7.1: after the 128-byte preamble and "DICM", group 0002 in explicit VR little endian.
 * DCMTK reads a damaged group leniently, GDCM (which decodes the pixels) aborts on an invalid
 * VR there (found by tfadFuzzDicomFolder): such a file is refused before GDCM sees it.
 */
std::string
FileMetaProblem(const fs::path & file)
{
  static const std::string kVrs = "AE AS AT CS DA DS DT FL FD IS LO LT OB OD OF OL OV OW PN SH SL SQ SS ST SV TM UC UI UL UN UR US UT UV";
  std::ifstream in(file, std::ios::binary);
  in.seekg(132);
  for (int element = 0; element < 1000; ++element)
  {
    unsigned char head[8];
    if (!in.read(reinterpret_cast<char *>(head), 8))
    {
      return "the file ends inside its meta information";
    }
    if (head[0] != 0x02 || head[1] != 0x00)
    {
      return {}; // the group ended: the data set follows
    }
    const std::string vr(reinterpret_cast<const char *>(head + 4), 2);
    if (vr[0] < 'A' || vr[0] > 'Z' || vr[1] < 'A' || vr[1] > 'Z' || kVrs.find(vr) == std::string::npos)
    {
      char tag[16];
      std::snprintf(tag, sizeof tag, "(0002,%02X%02X)", head[3], head[2]);
      return std::string("invalid VR in the meta information at ") + tag;
    }
    std::uint64_t length = std::uint64_t(head[6]) | std::uint64_t(head[7]) << 8;
    if (vr == "OB" || vr == "OD" || vr == "OF" || vr == "OL" || vr == "OV" || vr == "OW" || vr == "SQ" ||
        vr == "SV" || vr == "UC" || vr == "UN" || vr == "UR" || vr == "UT" || vr == "UV")
    {
      unsigned char wide[4];
      if (!in.read(reinterpret_cast<char *>(wide), 4))
      {
        return "the file ends inside its meta information";
      }
      length = std::uint64_t(wide[0]) | std::uint64_t(wide[1]) << 8 | std::uint64_t(wide[2]) << 16 |
               std::uint64_t(wide[3]) << 24;
    }
    in.seekg(std::streamoff(length), std::ios::cur);
  }
  return "the meta information does not end";
}

/** The stored value encoding: Image Pixel module and rescale. */
StoredValueEncoding
ReadEncoding(DcmDataset & ds, const fs::path & file)
{
  StoredValueEncoding e;
  e.bitsAllocated = UnsignedShort(ds, DCM_BitsAllocated, 0);
  e.bitsStored = UnsignedShort(ds, DCM_BitsStored, e.bitsAllocated);
  e.highBit = UnsignedShort(ds, DCM_HighBit, e.bitsStored - 1);
  const int representation = UnsignedShort(ds, DCM_PixelRepresentation, 0);
  if (representation > 1)
  {
    throw DicomError(DicomErrorCode::BadAttribute, file.string() + ": PixelRepresentation " + std::to_string(representation) +
                                                     " is neither 0 (unsigned) nor 1 (two's complement)");
  }
  e.isSigned = representation == 1;
  e.rescaleSlope = CheckedDecimal(ds, DCM_RescaleSlope, file).value_or(1.0);
  e.rescaleIntercept = CheckedDecimal(ds, DCM_RescaleIntercept, file).value_or(0.0);
  e.rescaleType = String(ds, DCM_RescaleType);
  if (Uint16 raw = 0; ds.findAndGetUint16(DCM_PixelPaddingValue, raw).good())
  {
    e.paddingValue = e.isSigned ? int(static_cast<Sint16>(raw)) : int(raw);
  }
  else if (Sint16 signedRaw = 0; ds.findAndGetSint16(DCM_PixelPaddingValue, signedRaw).good())
  {
    e.paddingValue = int(signedRaw);
  }
  return e;
}

/** The attributes of an image slice TFAD uses, its text in UTF-8. */
SliceHeader
ReadSliceAttributes(DcmDataset & ds, const fs::path & file)
{
  SliceHeader h;
  h.path = file.string();
  h.sopInstanceUID = String(ds, DCM_SOPInstanceUID);
  h.studyInstanceUID = String(ds, DCM_StudyInstanceUID);
  h.seriesInstanceUID = String(ds, DCM_SeriesInstanceUID);
  h.seriesDescription = String(ds, DCM_SeriesDescription);
  h.modality = String(ds, DCM_Modality);
  h.photometricInterpretation = String(ds, DCM_PhotometricInterpretation);
  h.instanceNumber = static_cast<int>(Decimal(ds, DCM_InstanceNumber).value_or(0));
  h.rows = static_cast<std::size_t>(UnsignedShort(ds, DCM_Rows, 0));
  h.columns = static_cast<std::size_t>(UnsignedShort(ds, DCM_Columns, 0));
  h.samplesPerPixel = UnsignedShort(ds, DCM_SamplesPerPixel, 1);
  h.numberOfFrames = static_cast<int>(Decimal(ds, DCM_NumberOfFrames).value_or(1));
  if (const auto p = Decimals<3>(ds, DCM_ImagePositionPatient, file))
  {
    h.imagePosition = glm::dvec3{ (*p)[0], (*p)[1], (*p)[2] };
  }
  h.imageOrientation = Decimals<6>(ds, DCM_ImageOrientationPatient, file);
  h.pixelSpacing = Decimals<2>(ds, DCM_PixelSpacing, file);
  h.sliceThickness = Decimal(ds, DCM_SliceThickness).value_or(0);
  h.windowCenter = Decimal(ds, DCM_WindowCenter);
  h.windowWidth = Decimal(ds, DCM_WindowWidth);
  h.gantryTiltTag = Decimal(ds, DCM_GantryDetectorTilt);
  h.encoding = ReadEncoding(ds, file);
  return h;
}

/** The transfer syntaxes whose pixel data GDCM decodes: native, RLE, JPEG, JPEG-LS, JPEG 2000. */
bool
PixelsDecodable(const std::string & transferSyntax)
{
  static const char * const decodable[] = {
    UID_LittleEndianImplicitTransferSyntax,   UID_LittleEndianExplicitTransferSyntax,   UID_BigEndianExplicitTransferSyntax,
    UID_RLELosslessTransferSyntax,            UID_JPEGProcess1TransferSyntax,           UID_JPEGProcess2_4TransferSyntax,
    UID_JPEGProcess14TransferSyntax,          UID_JPEGProcess14SV1TransferSyntax,       UID_JPEGLSLosslessTransferSyntax,
    UID_JPEGLSLossyTransferSyntax,            UID_JPEG2000LosslessOnlyTransferSyntax,   UID_JPEG2000TransferSyntax,
  };
  return std::find(std::begin(decodable), std::end(decodable), transferSyntax) != std::end(decodable);
}

/** Reads one file's header; returns a note instead when it is not an image we can use. */
std::optional<SliceHeader>
ReadHeader(const fs::path & file, std::string & note)
{
  const std::string name = file.filename().string();
  DcmFileFormat     format;
  // Values over 4 KiB (the pixel data) are left on disk: the scan reads headers only.
  const OFCondition loaded = format.loadFile(file.string().c_str(), EXS_Unknown, EGL_noChange, 4096, ERM_autoDetect);
  if (loaded.bad())
  {
    if (HasDicomMagic(file))
    {
      throw DicomError(DicomErrorCode::Damaged, file.string() + ": truncated or damaged DICOM file (" + loaded.text() + ")");
    }
    note = "skipped " + name + ": not a readable DICOM file (" + loaded.text() + ")";
    return std::nullopt;
  }
  if (HasDicomMagic(file))
  {
    if (const std::string problem = FileMetaProblem(file); !problem.empty())
    {
      throw DicomError(DicomErrorCode::Damaged, file.string() + ": damaged DICOM file (" + problem + ")");
    }
  }
  DcmDataset &      ds = *format.getDataset();
  const std::string mediaClass = String(*format.getMetaInfo(), DCM_MediaStorageSOPClassUID);
  if (mediaClass == UID_MediaStorageDirectoryStorage)
  {
    note = "skipped " + name + ": a DICOMDIR (media storage directory), not an image";
    return std::nullopt;
  }
  DcmElement * pixelData = nullptr;
  if (ds.findAndGetElement(DCM_PixelData, pixelData).bad() || pixelData == nullptr)
  {
    const std::string sopClass = String(ds, DCM_SOPClassUID);
    note = "skipped " + name + ": DICOM without pixel data" + (sopClass.empty() ? "" : " (SOP class " + sopClass + ")");
    return std::nullopt;
  }
  // Before GDCM sees the pixels (it aborts on some, Deflated Explicit VR among them).
  const std::string syntax = HasDicomMagic(file) ? String(*format.getMetaInfo(), DCM_TransferSyntaxUID)
                                                 : std::string(UID_LittleEndianImplicitTransferSyntax);
  if (!PixelsDecodable(syntax))
  {
    const DcmXfer known(syntax.c_str());
    throw DicomError(DicomErrorCode::Unsupported, file.string() + ": the transfer syntax " + syntax +
                                                    (known.getXfer() != EXS_Unknown ? std::string(" (") + known.getXferName() + ")" : "") +
                                                    " is not supported; convert the series to explicit VR little endian "
                                                    "(dcmconv +te) first");
  }
  // Text in UTF-8 whatever SpecificCharacterSet says, for the text and JSON output (a set iconv
  // does not know leaves it as stored; the JSON output then replaces what is not UTF-8).
  if (ds.tagExistsWithValue(DCM_SpecificCharacterSet))
  {
    ds.convertToUTF8();
  }
  return ReadSliceAttributes(ds, file);
}
} // namespace

DirectoryScan
ScanDicomPath(const std::string & path)
{
  // Problems are reported as exceptions and notes; DCMTK's own log would only repeat them.
  OFLog::configure(OFLogger::FATAL_LOG_LEVEL);
  DirectoryScan scan;
  scan.path = path;
  std::error_code error;
  const auto      status = fs::status(path, error);
  if (error || !fs::exists(status))
  {
    throw DicomError(DicomErrorCode::NotFound, path + ": no such file or folder");
  }
  std::vector<fs::path> files;
  if (fs::is_directory(status))
  {
    for (const auto & entry : fs::directory_iterator(path, error))
    {
      if (entry.is_regular_file())
      {
        files.push_back(entry.path());
      }
    }
    if (error)
    {
      throw DicomError(DicomErrorCode::Io, path + ": cannot list the folder (" + error.message() + ")");
    }
    std::sort(files.begin(), files.end());
  }
  else
  {
    files.push_back(path);
  }

  std::map<std::string, SeriesEntry> bySeries;
  for (const fs::path & file : files)
  {
    ++scan.filesSeen;
    std::string note;
    if (auto header = ReadHeader(file, note))
    {
      SeriesEntry & entry = bySeries[header->seriesInstanceUID];
      entry.seriesInstanceUID = header->seriesInstanceUID;
      entry.slices.push_back(std::move(*header));
    }
    else
    {
      scan.notes.push_back(note);
    }
  }
  for (auto & [uid, entry] : bySeries)
  {
    scan.series.push_back(std::move(entry));
  }
  std::stable_sort(scan.series.begin(), scan.series.end(), [](const SeriesEntry & a, const SeriesEntry & b) {
    return a.slices.size() > b.slices.size();
  });
  return scan;
}

const SeriesEntry &
SelectSeries(const DirectoryScan & scan, const std::string & seriesUID, std::string & choiceNote)
{
  choiceNote.clear();
  if (scan.filesSeen == 0)
  {
    throw DicomError(DicomErrorCode::NoImages, scan.path + ": the folder is empty");
  }
  if (scan.series.empty())
  {
    throw DicomError(DicomErrorCode::NoImages, scan.path + ": no DICOM images among " + std::to_string(scan.filesSeen) + " file(s)" +
                             (scan.notes.empty() ? "" : " (" + scan.notes.front() + ")"));
  }
  if (!seriesUID.empty())
  {
    for (const SeriesEntry & entry : scan.series)
    {
      if (entry.seriesInstanceUID == seriesUID)
      {
        return entry;
      }
    }
    throw DicomError(DicomErrorCode::NoSuchSeries, scan.path + ": no series with UID " + seriesUID);
  }
  if (scan.series.size() > 1)
  {
    choiceNote = std::to_string(scan.series.size()) + " series in " + scan.path + "; reading " +
                 scan.series.front().seriesInstanceUID + ", the one with the most slices (" +
                 std::to_string(scan.series.front().slices.size()) + "); choose another with --series UID";
  }
  return scan.series.front();
}

} // namespace tfad
