#ifndef tfadItkErrors_h
#define tfadItkErrors_h

#include <itkMacro.h>

#include <sstream>
#include <string>

namespace tfad::cli
{
/** An ITK exception's description on one line, for "tfad <command>: error: <file>: <problem>".
 *
 * Image IO libraries add a trace of their own (NRRD: one "[nrrd] function: ..." line per call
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
    if (line.rfind("[nrrd] ", 0) == 0)
    {
      const auto colon = line.find(": ");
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
