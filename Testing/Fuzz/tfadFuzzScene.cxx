// libFuzzer target: any bytes as a scene file, a transfer function (JSON) and a 3D Slicer
// presets.xml. Each parse must give a valid object or throw std::runtime_error; a crash, a
// sanitizer report or another exception (e.g. a JSON type error let through) is a bug.
#include "tfadScene.h"
#include "tfadTransferFunction.h"

#include <stdexcept>
#include <string>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t * data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char *>(data), size);
  try
  {
    tfad::Scene::FromJson(text).Validate();
  }
  catch (const std::runtime_error &)
  {
  }
  try
  {
    tfad::TransferFunction::FromJson(text);
  }
  catch (const std::runtime_error &)
  {
  }
  try
  {
    tfad::TransferFunction::FromSlicerPresets(text, "CT-AAA");
  }
  catch (const std::runtime_error &)
  {
  }
  return 0;
}
