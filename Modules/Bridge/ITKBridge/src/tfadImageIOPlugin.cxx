// The loadable ITK IO plugin: ITK's ObjectFactoryBase::LoadDynamicFactories opens every shared
// library in ITK_AUTOLOAD_PATH and calls its itkLoad(), so an unmodified ITK program reads
// `.tfad` files.
#include "tfadTFADImageIOFactory.h"

extern "C"
{
  __attribute__((visibility("default"))) itk::ObjectFactoryBase * itkLoad();
}

itk::ObjectFactoryBase *
itkLoad()
{
  static const tfad::TFADImageIOFactory::Pointer factory = tfad::TFADImageIOFactory::New();
  return factory;
}
