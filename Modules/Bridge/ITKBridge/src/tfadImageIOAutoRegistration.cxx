// Compiled into every program and library that links TFAD::ITKBridge (an INTERFACE source of
// the target), so itk::ImageFileReader finds TFADImageIO without a call to TFAD: the pattern
// of ITK's own generated *IOFactoryRegisterManager headers. It also references the factory,
// which keeps the bridge's objects in a static link.
#include "tfadTFADImageIOFactory.h"

namespace
{
struct TFADImageIOAutoRegistration
{
  TFADImageIOAutoRegistration() { tfad::TFADImageIOFactory::RegisterOneFactory(); }
};
const TFADImageIOAutoRegistration tfadImageIOAutoRegistration;
} // namespace
