#ifndef tfadSidecarArgument_h
#define tfadSidecarArgument_h

#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace tfad::bench
{
/** A measurement's data set: a lossless sidecar and the TF to measure it with. */
struct DataSetArgument
{
  std::string sidecar;
  std::string transferFunction;
};

/** A data set argument SIDECAR:TF.json, split at its last colon. */
inline DataSetArgument
SplitSidecarArgument(const std::string & argument)
{
  const std::size_t colon = argument.rfind(':');
  if (colon == std::string::npos)
  {
    throw std::invalid_argument(argument + ": expected SIDECAR:TF.json");
  }
  return { argument.substr(0, colon), argument.substr(colon + 1) };
}

/** \brief The main() of a measurement over data sets `tool SIDECAR:TF.json ...`: runs
 *  `measure(dataSets)`, and reports a usage error (exit 2) or a failure (exit 1) by its name. */
template <typename TMeasure>
int
RunOverDataSets(int argc, char ** argv, const char * tool, TMeasure && measure)
{
  if (argc < 2)
  {
    std::cerr << "usage: " << tool << " SIDECAR:TF.json ...\n";
    return 2;
  }
  try
  {
    std::vector<DataSetArgument> dataSets;
    for (int a = 1; a < argc; ++a)
    {
      dataSets.push_back(SplitSidecarArgument(argv[a]));
    }
    measure(dataSets);
  }
  catch (const std::exception & e)
  {
    std::cerr << tool << ": error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
} // namespace tfad::bench

#endif
