#ifndef tfadTFADImageIO_h
#define tfadTFADImageIO_h

#include "tfadLevel.h"

#include <itkImageIOBase.h>

#include <memory>

namespace tfad
{
class SidecarReader;

/** \class TFADImageIO
 * \brief Reads and writes `.tfad` sidecars through ITK's ImageFileReader and ImageFileWriter.
 *
 * Reading gives the volume of stored values (short) at a chosen level: L16 (the default) is
 * the stored volume; at L8, L4, L2 or L1 each block gives its 8^3 ... 1 low-pass samples, so
 * the volume has ceil(size / r) samples per axis with the spacing times r (r = 16 / side),
 * the origin unchanged (sample i lies on voxel i r). Set the level with SetReadLevel before
 * the reader updates. Streaming: a requested region decodes only the blocks it touches.
 *
 * Writing compresses a 2D or 3D short image losslessly. The description of the volume
 * travels in the meta-data dictionary (keys in tfadItkMetaData.h): reading puts the
 * sidecar's encoding, rescale, padding, modality and series UID there, and writing takes
 * them back, so a read-write round trip keeps them; an image without them is taken as
 * stored values with slope 1 and intercept 0.
 */
class TFADImageIO : public itk::ImageIOBase
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(TFADImageIO);

  using Self = TFADImageIO;
  using Superclass = itk::ImageIOBase;
  using Pointer = itk::SmartPointer<Self>;

  itkNewMacro(Self)
  itkTypeMacro(TFADImageIO, ImageIOBase)

  /** The level reading gives (L16 by default); throws itk::ExceptionObject for Discarded. */
  void  SetReadLevel(Level level);
  Level GetReadLevel() const { return m_ReadLevel; }

  /** Bytes read from the open sidecar so far: header, tables, index, meta-data and block parts. */
  std::uint64_t GetBytesRead() const;

  bool CanReadFile(const char * fileName) override;
  void ReadImageInformation() override;
  void Read(void * buffer) override;
  bool CanStreamRead() override { return true; }
  /** A 3D requested region is read as it is (ImageIOBase's default reads the whole image). */
  itk::ImageIORegion GenerateStreamableReadRegionFromRequestedRegion(const itk::ImageIORegion & requested) const override;

  bool CanWriteFile(const char * fileName) override;
  void WriteImageInformation() override {}
  void Write(const void * buffer) override;

  bool SupportsDimension(unsigned long dimension) override { return dimension == 2 || dimension == 3; }

protected:
  TFADImageIO();
  ~TFADImageIO() override;
  void PrintSelf(std::ostream & os, itk::Indent indent) const override;

private:
  /** The open sidecar of the current file name, opened if need be. */
  const SidecarReader & Reader();

  std::unique_ptr<SidecarReader> m_Reader;
  Level                          m_ReadLevel = Level::L16;
};

} // namespace tfad

#endif
