#include "tfadDicomSeriesWriter.h"
#include "tfadDicomError.h"

#include "tfadDicomSourceAttributes.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmdata/dcvrss.h>
#include <dcmtk/dcmdata/dcvrus.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace tfad
{
namespace
{
/** The source series' description with what was done after it, "STEREOTAXIS (TFAD lossless)",
 *  within SeriesDescription's 64 characters (LO): the source's is cut where both do not fit. */
std::string
AfterSourceDescription(const std::string & source, const std::string & done)
{
  constexpr std::size_t kLongString = 64;
  if (source.empty())
  {
    return done;
  }
  const std::size_t room = kLongString > done.size() + 3 ? kLongString - done.size() - 3 : 0;
  return source.substr(0, room) + " (" + done + ")";
}

std::string
NewUID()
{
  char buffer[100];
  dcmGenerateUniqueIdentifier(buffer, SITE_INSTANCE_UID_ROOT);
  return buffer;
}

std::string
DecimalString(std::initializer_list<double> values)
{
  std::ostringstream text;
  text.precision(10);
  bool first = true;
  for (double v : values)
  {
    text << (first ? "" : "\\") << (std::abs(v) < 1e-12 ? 0.0 : v);
    first = false;
  }
  return text.str();
}

void
Put(DcmDataset & dataset, const DcmTagKey & tag, const std::string & value)
{
  const OFCondition status = dataset.putAndInsertString(tag, value.c_str());
  if (status.bad())
  {
    throw DicomError(DicomErrorCode::Io, std::string("cannot set DICOM attribute ") + DcmTag(tag).getTagName() + ": " +
                             status.text());
  }
}

void
PutXS(DcmDataset & dataset, const DcmTagKey & tag, bool isSigned, int value)
{
  if (isSigned)
  {
    auto * element = new DcmSignedShort(DcmTag(tag, EVR_SS));
    element->putSint16(static_cast<Sint16>(value));
    dataset.insert(element, true);
  }
  else
  {
    auto * element = new DcmUnsignedShort(DcmTag(tag, EVR_US));
    element->putUint16(static_cast<Uint16>(value));
    dataset.insert(element, true);
  }
}
} // namespace

DicomSeriesWriter::DicomSeriesWriter(std::string directory, SeriesAttributes attributes)
  : m_Directory(std::move(directory))
  , m_Folder(m_Directory)
  , m_Attributes(std::move(attributes))
  , m_FrameOfReferenceUID(NewUID())
{
  RequireNewOrEmptyFolder(m_Directory);
  std::error_code error;
  if (const fs::path parent = fs::path(m_Directory).parent_path(); !parent.empty())
  {
    fs::create_directories(parent, error); // as `mkdir -p` would, for the folders above the series
  }
  fs::create_directory(m_Folder.TemporaryPath(), error);
  if (error)
  {
    throw DicomError(DicomErrorCode::Io, m_Directory + ": cannot create the output folder (" + error.message() + ")");
  }
  if (!m_Attributes.sourceAttributes.empty())
  {
    DcmDataset source;
    ParseSourceAttributes(m_Attributes.sourceAttributes, source);
    m_SourceInstances = TakeSourceInstances(source);
    OFString value;
    if (source.findAndGetOFString(DCM_StudyInstanceUID, value).good() && !value.empty())
    {
      m_Attributes.studyInstanceUID = value.c_str();
    }
    if (source.findAndGetOFString(DCM_FrameOfReferenceUID, value).good() && !value.empty())
    {
      m_FrameOfReferenceUID = value.c_str(); // the same patient coordinates, resampled or not
    }
    if (source.findAndGetOFString(DCM_SeriesInstanceUID, value).good())
    {
      m_SourceSeriesUID = value.c_str();
    }
  }
  if (m_Attributes.studyInstanceUID.empty())
  {
    m_Attributes.studyInstanceUID = NewUID();
  }
  if (m_Attributes.seriesInstanceUID.empty() || m_Attributes.seriesInstanceUID == m_SourceSeriesUID)
  {
    m_Attributes.seriesInstanceUID = NewUID();
  }
}

void
DicomSeriesWriter::Commit()
{
  m_Folder.Commit();
}

void
DicomSeriesWriter::RequireStoredRange(int instanceNumber, const std::int16_t * stored, std::size_t count) const
{
  const StoredValueEncoding & encoding = m_Attributes.encoding;
  for (std::size_t n = 0; n < count; ++n)
  {
    const bool isPadding = encoding.paddingValue && stored[n] == *encoding.paddingValue;
    if (!isPadding && (stored[n] < encoding.SmallestStoredValue() || stored[n] > encoding.LargestStoredValue()))
    {
      throw DicomError(DicomErrorCode::InvalidArgument, m_Directory + ": slice " + std::to_string(instanceNumber) + ": stored value " +
                               std::to_string(stored[n]) + " does not fit in " +
                               std::to_string(encoding.bitsStored) + " bits stored");
    }
  }
}

void
DicomSeriesWriter::PutIdentity(DcmDataset & ds, const char * date, const char * time) const
{
  // Patient and study
  Put(ds, DCM_PatientName, m_Attributes.patientName);
  Put(ds, DCM_PatientID, m_Attributes.patientID);
  Put(ds, DCM_PatientBirthDate, "");
  Put(ds, DCM_PatientSex, "O");
  Put(ds, DCM_StudyInstanceUID, m_Attributes.studyInstanceUID);
  Put(ds, DCM_StudyDate, date);
  Put(ds, DCM_StudyTime, time);
  Put(ds, DCM_StudyID, "1");
  Put(ds, DCM_AccessionNumber, "");
  Put(ds, DCM_ReferringPhysicianName, "");
  Put(ds, DCM_StudyDescription, m_Attributes.studyDescription);
  // Series and equipment
  Put(ds, DCM_Modality, m_Attributes.modality);
  Put(ds, DCM_SeriesInstanceUID, m_Attributes.seriesInstanceUID);
  Put(ds, DCM_SeriesNumber, std::to_string(m_Attributes.seriesNumber));
  Put(ds, DCM_SeriesDescription, m_Attributes.seriesDescription);
  Put(ds, DCM_SeriesDate, date);
  Put(ds, DCM_Manufacturer, "TFAD");
  // Type 2 and 2C of the CT IOD that nothing here knows: present and empty, as DICOM allows;
  // a source series' values replace them below.
  Put(ds, DCM_PatientPosition, "");
  Put(ds, DCM_Laterality, "");
  Put(ds, DCM_KVP, "");
  Put(ds, DCM_FrameOfReferenceUID, m_FrameOfReferenceUID);
  Put(ds, DCM_PositionReferenceIndicator, "");
}

void
DicomSeriesWriter::PutImage(DcmDataset & ds, int instanceNumber, const SliceGrid & grid) const
{
  const StoredValueEncoding & encoding = m_Attributes.encoding;
  // Image plane
  Put(ds, DCM_InstanceNumber, std::to_string(instanceNumber));
  Put(ds, DCM_AcquisitionNumber, ""); // type 2: known to be unknown
  Put(ds, DCM_ImagePositionPatient, DecimalString({ grid.origin[0], grid.origin[1], grid.origin[2] }));
  Put(ds, DCM_ImageOrientationPatient,
      DecimalString({ grid.rowAxis[0], grid.rowAxis[1], grid.rowAxis[2], grid.columnAxis[0], grid.columnAxis[1],
                      grid.columnAxis[2] }));
  Put(ds, DCM_PixelSpacing, DecimalString({ grid.rowSpacing, grid.columnSpacing }));
  Put(ds, DCM_SliceThickness, DecimalString({ m_Attributes.sliceThickness }));
  Put(ds, DCM_SliceLocation, DecimalString({ grid.origin[2] }));
  if (m_Attributes.gantryTiltTag)
  {
    Put(ds, DCM_GantryDetectorTilt, DecimalString({ *m_Attributes.gantryTiltTag }));
  }
  // Image pixel and rescale
  ds.putAndInsertUint16(DCM_SamplesPerPixel, 1);
  Put(ds, DCM_PhotometricInterpretation, "MONOCHROME2");
  ds.putAndInsertUint16(DCM_Rows, static_cast<Uint16>(grid.rows));
  ds.putAndInsertUint16(DCM_Columns, static_cast<Uint16>(grid.columns));
  ds.putAndInsertUint16(DCM_BitsAllocated, static_cast<Uint16>(encoding.bitsAllocated));
  ds.putAndInsertUint16(DCM_BitsStored, static_cast<Uint16>(encoding.bitsStored));
  ds.putAndInsertUint16(DCM_HighBit, static_cast<Uint16>(encoding.highBit));
  ds.putAndInsertUint16(DCM_PixelRepresentation, encoding.isSigned ? 1 : 0);
  Put(ds, DCM_RescaleIntercept, DecimalString({ encoding.rescaleIntercept }));
  Put(ds, DCM_RescaleSlope, DecimalString({ encoding.rescaleSlope }));
  if (!encoding.rescaleType.empty()) // type 1C: present with a value, or absent
  {
    Put(ds, DCM_RescaleType, encoding.rescaleType);
  }
  if (encoding.paddingValue)
  {
    PutXS(ds, DCM_PixelPaddingValue, encoding.isSigned, *encoding.paddingValue);
  }
  if (m_Attributes.windowCenter && m_Attributes.windowWidth)
  {
    Put(ds, DCM_WindowCenter, DecimalString({ *m_Attributes.windowCenter }));
    Put(ds, DCM_WindowWidth, DecimalString({ *m_Attributes.windowWidth }));
  }
}

void
DicomSeriesWriter::PutSourceAttributes(DcmDataset & ds) const
{
  ParseSourceAttributes(m_Attributes.sourceAttributes, ds);
  TakeSourceInstances(ds);
  // Laterality (2C) is for paired body parts: with a body part and no laterality from the
  // source, the empty placeholder must go.
  OFString bodyPart, laterality;
  if (ds.findAndGetOFString(DCM_BodyPartExamined, bodyPart).good() && !bodyPart.empty() &&
      !(ds.findAndGetOFString(DCM_Laterality, laterality).good() && !laterality.empty()))
  {
    delete ds.remove(DCM_Laterality);
  }
  Put(ds, DCM_SeriesInstanceUID, m_Attributes.seriesInstanceUID);
  Put(ds, DCM_SeriesNumber, std::to_string(m_Attributes.seriesNumber));
  OFString sourceDescription;
  ds.findAndGetOFString(DCM_SeriesDescription, sourceDescription);
  Put(ds, DCM_SeriesDescription, AfterSourceDescription(sourceDescription.c_str(), m_Attributes.seriesDescription));
  Put(ds, DCM_StudyInstanceUID, m_Attributes.studyInstanceUID);
  Put(ds, DCM_FrameOfReferenceUID, m_FrameOfReferenceUID);
}

void
DicomSeriesWriter::PutDerivation(DcmDataset & ds, int instanceNumber) const
{
  Put(ds, DCM_DerivationDescription,
      *m_Attributes.derivation + (m_SourceSeriesUID.empty() ? "" : " from series " + m_SourceSeriesUID));
  if (!m_SourceInstances.empty())
  {
    // The source slice nearest to this one along the stack (the same one when not resampled).
    const std::size_t sources = m_SourceInstances.size(), slices = std::max(m_Attributes.sliceCount, std::size_t(1));
    const std::size_t nearest = slices > 1 ? std::size_t(std::lround(double(instanceNumber - 1) *
                                                                       double(sources - 1) / double(slices - 1)))
                                           : 0;
    const SourceInstance & source = m_SourceInstances[std::min(nearest, sources - 1)];
    DcmItem *              item = nullptr;
    if (ds.findOrCreateSequenceItem(DCM_SourceImageSequence, item, 0).good() && item != nullptr)
    {
      item->putAndInsertString(DCM_ReferencedSOPClassUID, source.sopClassUID.c_str());
      item->putAndInsertString(DCM_ReferencedSOPInstanceUID, source.sopInstanceUID.c_str());
    }
  }
}

void
DicomSeriesWriter::WriteSlice(int instanceNumber, const SliceGrid & grid, const std::int16_t * stored)
{
  const std::size_t count = grid.columns * grid.rows;
  RequireStoredRange(instanceNumber, stored, count);
  std::string sopInstanceUID;
  {
    std::lock_guard<std::mutex> lock(m_Mutex); // UID generation is not guaranteed thread-safe
    sopInstanceUID = NewUID();
  }
  DcmFileFormat file;
  DcmDataset &  ds = *file.getDataset();
  char          date[16], time[16];
  std::time_t   now = std::time(nullptr);
  std::tm       utc{};
  gmtime_r(&now, &utc);
  std::strftime(date, sizeof date, "%Y%m%d", &utc);
  std::strftime(time, sizeof time, "%H%M%S", &utc);
  Put(ds, DCM_SOPClassUID, UID_CTImageStorage);
  Put(ds, DCM_SOPInstanceUID, sopInstanceUID);
  Put(ds, DCM_ImageType, m_Attributes.derivation ? "DERIVED\\SECONDARY\\AXIAL" : "ORIGINAL\\PRIMARY\\AXIAL");
  Put(ds, DCM_SpecificCharacterSet, "ISO_IR 100");
  PutIdentity(ds, date, time);
  PutImage(ds, instanceNumber, grid);
  if (!m_Attributes.sourceAttributes.empty())
  {
    PutSourceAttributes(ds);
  }
  if (m_Attributes.derivation)
  {
    PutDerivation(ds, instanceNumber);
  }
  // Same bits for signed and unsigned storage: OW carries the 16-bit pattern.
  const OFCondition pixels =
    ds.putAndInsertUint16Array(DCM_PixelData, reinterpret_cast<const Uint16 *>(stored), static_cast<unsigned long>(count));
  if (pixels.bad())
  {
    throw DicomError(DicomErrorCode::Io, std::string("cannot set pixel data: ") + pixels.text());
  }

  char name[32];
  std::snprintf(name, sizeof name, "IM%05d.dcm", instanceNumber);
  const std::string path = (fs::path(m_Folder.TemporaryPath()) / name).string();
  const OFCondition saved = file.saveFile(path.c_str(), EXS_LittleEndianExplicit);
  if (saved.bad())
  {
    throw DicomError(DicomErrorCode::Io, (fs::path(m_Directory) / name).string() + ": cannot write (" + saved.text() + ")");
  }
}

} // namespace tfad
