#include "tfadTFADImageIOFactory.h"

#include "tfadTFADImageIO.h"

#include <itkVersion.h>

#include <mutex>

namespace tfad
{
TFADImageIOFactory::TFADImageIOFactory()
{
  this->RegisterOverride("itkImageIOBase", "tfad::TFADImageIO", "TFAD sidecar (.tfad) IO", true,
                         itk::CreateObjectFunction<TFADImageIO>::New());
}

void
TFADImageIOFactory::RegisterOneFactory()
{
  static std::once_flag once;
  std::call_once(once, [] { ObjectFactoryBase::RegisterFactoryInternal(Self::New()); });
}

const char *
TFADImageIOFactory::GetITKSourceVersion() const
{
  return ITK_SOURCE_VERSION;
}

const char *
TFADImageIOFactory::GetDescription() const
{
  return "TFAD blocked 5/3 wavelet sidecar ImageIO";
}

} // namespace tfad
