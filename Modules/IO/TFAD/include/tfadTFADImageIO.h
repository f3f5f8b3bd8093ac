#ifndef tfadTFADImageIO_h
#define tfadTFADImageIO_h

#include <itkImageIOBase.h>

#include <memory>

namespace tfad
{
class SidecarReader;

/** \class TFADImageIO
 * \brief Reads and writes `.tfad` sidecars through ITK's ImageFileReader and ImageFileWriter.
 *
 * Reading gives the full-resolution volume of stored values (short). Writing compresses a
 * 2D or 3D short image losslessly; its values are taken as stored values with slope 1 and
 * intercept 0. The rescale, padding value, modality and series UID of a sidecar are in the
 * meta-data dictionary as "tfad.RescaleSlope", "tfad.RescaleIntercept", "tfad.PaddingValue",
 * "tfad.Modality" and "tfad.SeriesInstanceUID".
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

  bool CanReadFile(const char * fileName) override;
  void ReadImageInformation() override;
  void Read(void * buffer) override;

  bool CanWriteFile(const char * fileName) override;
  void WriteImageInformation() override {}
  void Write(const void * buffer) override;

  bool SupportsDimension(unsigned long dimension) override { return dimension == 2 || dimension == 3; }

protected:
  TFADImageIO();
  ~TFADImageIO() override;
  void PrintSelf(std::ostream & os, itk::Indent indent) const override;

private:
  std::unique_ptr<SidecarReader> m_Reader;
};

} // namespace tfad

#endif
