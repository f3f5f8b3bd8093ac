// tfad: transfer-function based adaptive decompression, from the command line.
#include "tfadMemoryLimit.h"
#include "tfadCommands.h"
#include "tfadDicomVolumeReader.h"
#include "tfadImageFiles.h"
#include "tfadItkErrors.h"
#include "tfadSidecarFormat.h"
#include "tfadItkThreads.h"
#include "tfadParallel.h"

#include <itkVersion.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <unistd.h>
#include <iostream>
#include <string>
#include <vector>

namespace tfad::cli
{
void
AddThreadsOption(CLI::App & command, unsigned & threads)
{
  command.add_option("--threads", threads, "Worker threads, for ITK and TFAD alike (default: "
                                            "ITK_GLOBAL_DEFAULT_NUMBER_OF_THREADS, else the hardware's)")
    ->check(CLI::Range(1u, 1024u))
    ->default_str("");
}

const CLI::Validator &
FiniteNumber()
{
  static const CLI::Validator finite(
    [](std::string & text) {
      double value = 0;
      if (text.empty() || !CLI::detail::lexical_cast(text, value) || !std::isfinite(value))
      {
        return "'" + text + "' is not a finite number";
      }
      return std::string();
    },
    "NUMBER");
  return finite;
}

const CLI::Validator &
PositiveNumber()
{
  static const CLI::Validator positive(
    [](std::string & text) {
      double value = 0;
      if (!CLI::detail::lexical_cast(text, value) || !(value > 0) || !std::isfinite(value))
      {
        return "'" + text + "' is not a positive number";
      }
      return std::string();
    },
    "POSITIVE");
  return positive;
}

void
AddForceOption(CLI::App & command, bool & force)
{
  command.add_flag("-f,--force", force, "Replace output files that exist (a new file replaces the old once complete)");
}

void
RequireFileOutput(const std::string & path, bool force)
{
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
  {
    throw std::runtime_error(path + ": is a folder; give a file name");
  }
  if (!force && std::filesystem::exists(path, error))
  {
    throw std::runtime_error(path + ": exists; --force replaces it");
  }
  // Before the work, not after it: the folder the file goes into.
  const std::filesystem::path folder = std::filesystem::absolute(path, error).parent_path();
  if (!std::filesystem::is_directory(folder, error))
  {
    throw std::runtime_error(path + ": the folder " + folder.string() + " does not exist");
  }
  if (::access(folder.c_str(), W_OK) != 0)
  {
    throw std::runtime_error(path + ": the folder " + folder.string() + " is not writable");
  }
}

void
HideEmptyDefaults(CLI::App & app)
{
  for (CLI::App * command : app.get_subcommands({}))
  {
    for (CLI::Option * option : command->get_options())
    {
      if (option->get_default_str() == "[]")
      {
        option->default_str("");
      }
    }
  }
}

unsigned
UseThreads(unsigned requested)
{
  return requested > 0 ? SetNumberOfThreads(requested) : ThreadCount();
}
} // namespace tfad::cli

namespace
{
/** What `tfad --version` prints: this build and the libraries it reads and writes with. */
std::string
VersionText()
{
  return std::string("tfad " TFAD_VERSION " (" TFAD_BUILD_TYPE " build, sidecar format ") +
         std::to_string(tfad::sidecar::kVersion) + ")\nITK " + itk::Version::GetITKVersion() + "\n" +
         tfad::DicomLibraryVersions() + "\n" + tfad::ImageLibraryVersions();
}

/** " <subcommand>" as the user gave it, or nothing. */
std::string
CommandName(const CLI::App & app)
{
  return app.get_subcommands().empty() ? "" : " " + app.get_subcommands().front()->get_name();
}
/** The arguments with options given before the command moved after it, as git takes
 *  `git -C DIR status`: `tfad --threads 1 info X` is `tfad info --threads 1 X`. Alone or before
 *  no command (`tfad --version`, `tfad --help`) they stay where they are. */
std::vector<std::string>
CommandFirst(int argc, char ** argv, CLI::App & app)
{
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0].empty() || args[0][0] != '-')
  {
    return args;
  }
  const auto isCommand = [&](const std::string & word) {
    const auto commands = app.get_subcommands({});
    return std::any_of(commands.begin(), commands.end(), [&](const CLI::App * c) { return c->get_name() == word; });
  };
  for (std::size_t k = 1; k < args.size(); ++k)
  {
    if (isCommand(args[k]))
    {
      std::rotate(args.begin(), args.begin() + std::ptrdiff_t(k), args.begin() + std::ptrdiff_t(k + 1));
      break;
    }
  }
  return args;
}
} // namespace

int
main(int argc, char ** argv)
{
  // Past a file size limit (ulimit -f) a write must fail and be reported, not kill the process
  // and leave its temporary behind.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{ "TFAD: lossless blocked wavelet storage of CT series and transfer-function based adaptive "
                "decompression for volume rendering." };
  app.require_subcommand(1);
  app.set_version_flag("-V,--version", VersionText(), "Print the version of tfad and its libraries and exit");
  // Every option bound to a variable shows its default in --help.
  app.option_defaults()->always_capture_default();
  tfad::cli::RegisterPhantomCommand(app);
  tfad::cli::RegisterInfoCommand(app);
  tfad::cli::RegisterConvertCommand(app);
  tfad::cli::RegisterCompressCommand(app);
  tfad::cli::RegisterDecompressCommand(app);
  tfad::cli::RegisterRenderCommand(app);
  tfad::cli::RegisterDiffCommand(app);
  tfad::cli::RegisterSelectCommand(app);
  tfad::cli::RegisterExperimentCommand(app);
  tfad::cli::HideEmptyDefaults(app);
  try
  {
    std::vector<std::string> args = CommandFirst(argc, argv, app);
    std::reverse(args.begin(), args.end()); // CLI11 takes them last first
    app.parse(args);
  }
  catch (const CLI::ParseError & e)
  {
    if (e.get_exit_code() == 0) // --help
    {
      return app.exit(e);
    }
    const std::string command = CommandName(app);
    if (command.empty() && argc > 1 && argv[1][0] != '-') // an unknown command
    {
      std::string commands;
      for (const CLI::App * sub : app.get_subcommands({}))
      {
        commands += (commands.empty() ? "" : ", ") + sub->get_name();
      }
      std::cerr << "tfad: '" << argv[1] << "' is not a tfad command; the commands are " << commands << ".\n";
      return 2;
    }
    std::cerr << "tfad" << command << ": error: " << e.what() << "\nRun 'tfad" << command
              << " --help' for the options.\n";
    return 2;
  }
  catch (const tfad::cli::UsageError & e)
  {
    const std::string command = CommandName(app);
    std::cerr << "tfad" << command << ": error: " << e.what() << "\nRun 'tfad" << command << " --help' for the options.\n";
    return 2;
  }
  catch (const itk::ExceptionObject & e)
  {
    std::cerr << "tfad" << CommandName(app) << ": error: " << tfad::cli::ItkProblem(e) << '\n';
    return 1;
  }
  catch (const std::bad_alloc &)
  {
    // An allocation that passed the memory limit's checks and still failed (other programs,
    // an address-space limit): say so, and what to set.
    std::cerr << "tfad" << CommandName(app) << ": error: out of memory (limit " << tfad::ByteCountText(tfad::MemoryLimit())
              << "); free memory, or set TFAD_MEMORY_LIMIT to what this machine can give\n";
    return 1;
  }
  catch (const std::exception & e)
  {
    std::cerr << "tfad" << CommandName(app) << ": error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
