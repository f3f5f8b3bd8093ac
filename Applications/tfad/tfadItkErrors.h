#ifndef tfadItkErrors_h
#define tfadItkErrors_h

#include <itkMacro.h>

#include <sstream>
#include <string>

namespace tfad::cli
{
/** An ITK exception's description on one line, for "tfad <command>: error: <file>: <problem>".
 *
 * Without ITK's "ITK ERROR: Class(address):" prefix. Image IO libraries add a trace of their own (NRRD: one "[nrrd] function: ..." line per call
 * level, most saying only "trouble"): the lines that say something are kept, without the
 * function names, each once.
 */
inline std::string
ItkProblem(const itk::ExceptionObject & e)
{
  std::istringstream lines(e.GetDescription());
  std::string        line, text, last;
  while (std::getline(lines, line))
  {
    // "ITK ERROR: Class(0x55d0c2a1b2c0): problem" and "[nrrd] function: problem": the problem.
    if (line.rfind("[nrrd] ", 0) == 0 || line.rfind("ITK ERROR: ", 0) == 0)
    {
      const auto colon = line.find(": ", line.rfind("ITK ERROR: ", 0) == 0 ? 11 : 0);
      line = colon == std::string::npos ? std::string() : line.substr(colon + 2);
    }
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r'))
    {
      line.pop_back();
    }
    if (line.empty() || line.back() == ':' || line == "trouble" || line == last)
    {
      continue;
    }
    text += (text.empty() ? "" : "; ") + line;
    last = line;
  }
  return text.empty() ? std::string(e.GetDescription()) : text;
}
} // namespace tfad::cli

#endif
