#ifndef tfadTFADImageIOFactory_h
#define tfadTFADImageIOFactory_h

#include <itkObjectFactoryBase.h>

namespace tfad
{
/** \class TFADImageIOFactory
 * \brief Makes TFADImageIO available to ITK's ImageFileReader and ImageFileWriter.
 *
 * Call TFADImageIOFactory::RegisterOneFactory() once (tfad::RegisterImageIOFactories() does).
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

  static void RegisterOneFactory() { ObjectFactoryBase::RegisterFactoryInternal(Self::New()); }

protected:
  TFADImageIOFactory();
  ~TFADImageIOFactory() override = default;
};

} // namespace tfad

#endif
