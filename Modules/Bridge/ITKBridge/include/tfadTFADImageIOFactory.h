#ifndef tfadTFADImageIOFactory_h
#define tfadTFADImageIOFactory_h

#include <itkObjectFactoryBase.h>

namespace tfad
{
/** \class TFADImageIOFactory
 * \brief Makes TFADImageIO available to ITK's ImageFileReader and ImageFileWriter.
 *
 * It registers itself in every program that links TFAD::ITKBridge (tfadImageIOAutoRegistration.cxx
 * is compiled into each, as ITK's own *IOFactoryRegisterManager does), and the loadable
 * plugin tfadITKImageIOPlugin brings it to programs that do not link TFAD through
 * ITK_AUTOLOAD_PATH. RegisterOneFactory registers it once however often it is called.
 */
class TFADImageIOFactory : public itk::ObjectFactoryBase
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(TFADImageIOFactory);

  using Self = TFADImageIOFactory;
  using Superclass = itk::ObjectFactoryBase;
  using Pointer = itk::SmartPointer<Self>;

  const char * GetITKSourceVersion() const override;
  const char * GetDescription() const override;

  itkFactorylessNewMacro(Self)
  itkTypeMacro(TFADImageIOFactory, ObjectFactoryBase)

  static void RegisterOneFactory();

protected:
  TFADImageIOFactory();
  ~TFADImageIOFactory() override = default;
};

} // namespace tfad

#endif
