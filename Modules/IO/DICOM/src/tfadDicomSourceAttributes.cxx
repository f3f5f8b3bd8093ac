#include "tfadDicomSourceAttributes.h"
#include "tfadDicomError.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcistrmb.h>
#include <dcmtk/dcmdata/dcostrmb.h>
#include <dcmtk/dcmdata/dcsequen.h>

#include <stdexcept>

namespace tfad
{
namespace
{
// Patient, general study, patient study, general series, frame of reference and general
// equipment modules, and the CT acquisition values a reader of a derived series looks for.
const DcmTagKey kSourceTags[] = {
  DCM_SpecificCharacterSet,
  DCM_PatientName, DCM_PatientID, DCM_IssuerOfPatientID, DCM_PatientBirthDate, DCM_PatientSex,
  DCM_PatientAge, DCM_PatientSize, DCM_PatientWeight,
  DCM_StudyInstanceUID, DCM_StudyDate, DCM_StudyTime, DCM_AccessionNumber, DCM_ReferringPhysicianName,
  DCM_StudyID, DCM_StudyDescription,
  DCM_SeriesInstanceUID, DCM_SeriesNumber, DCM_SeriesDate, DCM_SeriesTime, DCM_SeriesDescription,
  DCM_BodyPartExamined, DCM_Laterality, DCM_PatientPosition, DCM_ProtocolName,
  DCM_FrameOfReferenceUID, DCM_PositionReferenceIndicator,
  DCM_Manufacturer, DCM_InstitutionName, DCM_StationName, DCM_ManufacturerModelName, DCM_DeviceSerialNumber,
  DCM_SoftwareVersions,
  DCM_KVP, DCM_ConvolutionKernel, DCM_AcquisitionDate, DCM_AcquisitionTime,
};
} // namespace

std::vector<std::uint8_t>
CaptureSourceAttributes(const std::string & file, const std::vector<std::string> & instanceUIDs)
{
  DcmFileFormat format;
  if (const OFCondition status = format.loadFile(file.c_str(), EXS_Unknown, EGL_noChange, 4096); status.bad())
  {
    throw DicomError(DicomErrorCode::Damaged, file + ": cannot read its attributes (" + status.text() + ")");
  }
  DcmDataset & source = *format.getDataset();
  DcmDataset   kept;
  for (const DcmTagKey & tag : kSourceTags)
  {
    DcmElement * element = nullptr;
    if (source.findAndGetElement(tag, element).good() && element != nullptr)
    {
      kept.insert(static_cast<DcmElement *>(element->clone()), true);
    }
  }
  OFString sopClass;
  source.findAndGetOFString(DCM_SOPClassUID, sopClass);
  for (const std::string & uid : instanceUIDs)
  {
    DcmItem * item = nullptr;
    if (kept.findOrCreateSequenceItem(DCM_ReferencedInstanceSequence, item, -2).good() && item != nullptr)
    {
      item->putAndInsertString(DCM_ReferencedSOPClassUID, sopClass.c_str());
      item->putAndInsertString(DCM_ReferencedSOPInstanceUID, uid.c_str());
    }
  }
  const E_TransferSyntax syntax = EXS_LittleEndianExplicit;
  std::vector<std::uint8_t> bytes(kept.calcElementLength(syntax, EET_ExplicitLength) + 64);
  DcmOutputBufferStream     out(bytes.data(), offile_off_t(bytes.size()));
  kept.transferInit();
  const OFCondition written = kept.write(out, syntax, EET_ExplicitLength, nullptr);
  kept.transferEnd();
  void *       data = nullptr;
  offile_off_t length = 0;
  out.flushBuffer(data, length);
  if (written.bad())
  {
    throw DicomError(DicomErrorCode::Io, file + ": cannot keep its attributes (" + written.text() + ")");
  }
  bytes.resize(std::size_t(length));
  return bytes;
}

void
ParseSourceAttributes(const std::vector<std::uint8_t> & bytes, DcmDataset & dataset)
{
  DcmInputBufferStream in;
  in.setBuffer(bytes.data(), offile_off_t(bytes.size()));
  in.setEos();
  DcmDataset parsed;
  parsed.transferInit();
  const OFCondition status = parsed.read(in, EXS_LittleEndianExplicit);
  parsed.transferEnd();
  if (status.bad())
  {
    throw DicomError(DicomErrorCode::Damaged, std::string("the source series' attributes are damaged (") + status.text() + ")");
  }
  while (DcmElement * element = parsed.remove(static_cast<unsigned long>(0)))
  {
    dataset.insert(element, true);
  }
}

std::vector<SourceInstance>
TakeSourceInstances(DcmDataset & dataset)
{
  std::vector<SourceInstance> instances;
  DcmSequenceOfItems *        sequence = nullptr;
  if (dataset.findAndGetSequence(DCM_ReferencedInstanceSequence, sequence).good() && sequence != nullptr)
  {
    for (unsigned long n = 0; n < sequence->card(); ++n)
    {
      OFString sopClass, sopInstance;
      sequence->getItem(n)->findAndGetOFString(DCM_ReferencedSOPClassUID, sopClass);
      sequence->getItem(n)->findAndGetOFString(DCM_ReferencedSOPInstanceUID, sopInstance);
      instances.push_back({ sopClass.c_str(), sopInstance.c_str() });
    }
    delete dataset.remove(DCM_ReferencedInstanceSequence);
  }
  return instances;
}

} // namespace tfad
