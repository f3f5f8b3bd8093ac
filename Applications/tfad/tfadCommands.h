#ifndef tfadCommands_h
#define tfadCommands_h

#include <CLI/App.hpp>

#include <stdexcept>
#include <string>

namespace tfad::cli
{
/** A number above 0 and finite, with a short message: CLI::PositiveNumber prints its range
 *  up to the largest double, 309 digits. */
const CLI::Validator & PositiveNumber();
/** A finite number: refuses an empty value (CLI11 would take it as 0), nan and inf. */
const CLI::Validator & FiniteNumber();

/** A usage error found after parsing (an output name tfad cannot write, say): exit code 2, as a bad flag. */
struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/** Adds `--threads N` to a subcommand; the default (0) keeps ITK's global default. */
void AddThreadsOption(CLI::App & command, unsigned & threads);
/** Adds `--force`: output files that exist are replaced (folders never are). */
void AddForceOption(CLI::App & command, bool & force);
/** Before any work: throws std::runtime_error if `path` is a folder, a file that exists without --force, or
 *  in a folder that does not exist or cannot be written.
 *  The rule of every command: an output file is replaced only with --force, and then only once the new
 *  one is complete; an output folder must be new or empty (RequireNewOrEmptyFolder). */
void RequireFileOutput(const std::string & path, bool force);

/** Clears the "[]" CLI11 shows as the default of an empty list: such options say their default in words. */
void HideEmptyDefaults(CLI::App & app);
/** Applies a `--threads` value (0: the default) to ITK and TFAD; returns the thread count in force. */
unsigned UseThreads(unsigned requested);

void RegisterPhantomCommand(CLI::App & app);
void RegisterInfoCommand(CLI::App & app);
void RegisterConvertCommand(CLI::App & app);
void RegisterCompressCommand(CLI::App & app);
void RegisterDecompressCommand(CLI::App & app);
void RegisterRenderCommand(CLI::App & app);
void RegisterDiffCommand(CLI::App & app);
void RegisterSelectCommand(CLI::App & app);
void RegisterExperimentCommand(CLI::App & app);

} // namespace tfad::cli

#endif
