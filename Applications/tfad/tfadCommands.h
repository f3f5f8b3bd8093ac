#ifndef tfadCommands_h
#define tfadCommands_h

#include <CLI/App.hpp>

#include <string>

namespace tfad::cli
{
/** A number above 0 and finite, with a short message: CLI::PositiveNumber prints its range
 *  up to the largest double, 309 digits. */
const CLI::Validator & PositiveNumber();

/** Adds `--threads N` to a subcommand; the default (0) keeps ITK's global default. */
void AddThreadsOption(CLI::App & command, unsigned & threads);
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
