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
 * Reading gives, as GDCMImageIO does, modality values (slope * stored + intercept: Hounsfield
 * units for CT) at a chosen level, as short where they are whole numbers that short holds for
 * every stored value the encoding allows, else as float; StoredValuesOn() gives the stored
 * values (short) instead, and so does the environment variable TFAD_IMAGEIO_VALUES=stored for
 * a program that loads TFAD as a plugin. L16 (the default level) is the stored volume; at L8, L4, L2 or L1 each block gives its 8^3 ... 1 low-pass samples, so
 * the volume has ceil(size / r) samples per axis with the spacing times r (r = 16 / side),
 * the origin unchanged (sample i lies on voxel i r). Set the level with SetReadLevel before
 * the reader updates. Streaming: a requested region decodes only the blocks it touches.
 *
 * Writing compresses a 2D or 3D short image losslessly (or float modality values that map back
 * to stored values exactly). The description of the volume travels in the meta-data
 * dictionary (keys in tfadItkMetaData.h): reading puts the sidecar's encoding, rescale,
 * padding, modality, series UID and which values the image holds there, and writing takes
 * them back, so a read-write round trip keeps them; an image without them is taken as stored
 * values with slope 1 and intercept 0.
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

  /** Stored values instead of modality values (off by default, on with TFAD_IMAGEIO_VALUES=stored). */
  itkSetMacro(StoredValues, bool);
  itkGetConstMacro(StoredValues, bool);
  itkBooleanMacro(StoredValues);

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

  /** Decodes the IO region's stored values into `out`. */
  void ReadStored(std::int16_t * out);

  std::unique_ptr<SidecarReader> m_Reader;
  std::string                    m_ReaderFileName; ///< what m_Reader was opened from (its Path() hides a URL's credentials)
  Level                          m_ReadLevel = Level::L16;
  bool                           m_StoredValues = false;
};

} // namespace tfad

#endif
