#include "tfadAppearance.h"
#include "tfadTransferFunctionError.h"

#include <stdexcept>

namespace tfad
{
std::string
CompositingName(Compositing compositing)
{
  switch (compositing)
  {
    case Compositing::Maximum:
      return "mip";
    case Compositing::Minimum:
      return "minip";
    default:
      return "composite";
  }
}

std::vector<std::string>
CompositingNames()
{
  return { "composite", "mip", "minip" };
}

Compositing
ParseCompositing(const std::string & name)
{
  for (const Compositing c : { Compositing::Emission, Compositing::Maximum, Compositing::Minimum })
  {
    if (CompositingName(c) == name)
    {
      return c;
    }
  }
  throw TransferFunctionError(TransferFunctionErrorCode::UnknownName, "unknown compositing '" + name + "' (composite, mip or minip)");
}

} // namespace tfad
