#include "tfadTFADImageIOFactory.h"

#include "tfadTFADImageIO.h"

#include <itkVersion.h>

namespace tfad
{
TFADImageIOFactory::TFADImageIOFactory()
{
  this->RegisterOverride("itkImageIOBase", "tfad::TFADImageIO", "TFAD sidecar (.tfad) IO", true,
                         itk::CreateObjectFunction<TFADImageIO>::New());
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
