// tfad: transfer-function based adaptive decompression, from the command line.
#include "tfadCommands.h"
#include "tfadItkThreads.h"
#include "tfadParallel.h"

#include <CLI/CLI.hpp>

#include <csignal>
#include <iostream>

namespace tfad::cli
{
void
AddThreadsOption(CLI::App & command, unsigned & threads)
{
  command.add_option("--threads", threads, "Worker threads, for ITK and TFAD alike (default: "
                                            "ITK_GLOBAL_DEFAULT_NUMBER_OF_THREADS, else the hardware's)")
    ->check(CLI::Range(1u, 1024u));
}

unsigned
UseThreads(unsigned requested)
{
  return requested > 0 ? SetNumberOfThreads(requested) : ThreadCount();
}
} // namespace tfad::cli

int
main(int argc, char ** argv)
{
  // Past a file size limit (ulimit -f) a write must fail and be reported, not kill the process
  // and leave its temporary behind.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{ "TFAD: lossless blocked wavelet storage of CT series and transfer-function based adaptive "
                "decompression for volume rendering." };
  app.require_subcommand(1);
  tfad::cli::RegisterPhantomCommand(app);
  tfad::cli::RegisterInfoCommand(app);
  tfad::cli::RegisterConvertCommand(app);
  tfad::cli::RegisterCompressCommand(app);
  tfad::cli::RegisterDecompressCommand(app);
  tfad::cli::RegisterRenderCommand(app);
  tfad::cli::RegisterDiffCommand(app);
  tfad::cli::RegisterSelectCommand(app);
  tfad::cli::RegisterExperimentCommand(app);
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError & e)
  {
    return app.exit(e);
  }
  catch (const std::exception & e)
  {
    const std::string command = app.get_subcommands().empty() ? "" : " " + app.get_subcommands().front()->get_name();
    std::cerr << "tfad" << command << ": error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
