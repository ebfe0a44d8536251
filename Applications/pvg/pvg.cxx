// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg: every PVG capability as a batch subcommand (`pvg --help` lists them).
#include "pvgAtomicFile.h"
#include "pvgCommand.h"
#include "pvgCommandLine.h"
#include "pvgConfigure.h"
#include "pvgError.h"

#include <vtkLogger.h>
#include <vtkObject.h>

#include <algorithm>
#include <csignal>
#include <exception>
#include <iostream>
#include <new>

namespace pvg
{
namespace cli
{
std::vector<Command>& Commands()
{
  static std::vector<Command> commands;
  return commands;
}

Registration::Registration(Command command)
{
  auto& commands = Commands();
  commands.push_back(std::move(command));
  std::sort(commands.begin(), commands.end(),
            [](const Command& a, const Command& b) { return a.Name < b.Name; });
}
}
}

namespace
{
void PrintUsage(std::ostream& out)
{
  out << "usage: pvg COMMAND [ARGS...]\n\n"
         "PVG " PVG_VERSION_STRING " - Practical Volume Graphics from the command line.\n\n"
         "commands:\n";
  for (const auto& command : pvg::cli::Commands())
  {
    out << "  " << command.Name
        << std::string(std::max<std::size_t>(2, 10 - command.Name.size()), ' ') << command.Summary
        << "\n";
  }
  out << "\n'pvg COMMAND --help' explains a command. Bad input exits with status 2.\n";
}
}

int main(int argc, char* argv[])
{
  // VTK's own warnings go to stderr as they would in any VTK program, but PVG's commands
  // report problems themselves as one line: keep VTK's logger quiet below errors.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_ERROR);
  vtkObject::GlobalWarningDisplayOff();
  // Past a file-size limit (ulimit -f) a write then fails, which PVG reports, rather than the
  // signal killing pvg with its temporaries left behind.
  std::signal(SIGXFSZ, SIG_IGN);

  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")
  {
    PrintUsage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? pvg::cli::ExitBadInput : pvg::cli::ExitSuccess;
  }
  const std::string name = argv[1];
  if (name == "--version")
  {
    std::cout << "pvg " PVG_VERSION_STRING "\n";
    return pvg::cli::ExitSuccess;
  }
  for (const auto& command : pvg::cli::Commands())
  {
    if (command.Name == name)
    {
      pvg::cli::Arguments args(argv + 2, argv + argc);
      if (std::find(args.begin(), args.end(), "--help") != args.end() ||
          std::find(args.begin(), args.end(), "-h") != args.end())
      {
        std::cout << command.Usage;
        return pvg::cli::ExitSuccess;
      }
      try
      {
        // Every output of the command is staged and committed together, only on success:
        // a command that fails part-way leaves every existing file as it was.
        pvg::OutputTransaction outputs;
        const int code = command.Run(args);
        if (code == pvg::cli::ExitSuccess)
        {
          outputs.Commit();
        }
        return code;
      }
      catch (const std::bad_alloc&)
      {
        pvg::cli::PrintError(name + ": not enough memory for this input");
        return pvg::cli::ExitBadInput;
      }
      catch (const pvg::Error& e)
      {
        // Bad input: a file that cannot be read, a malformed stroke, a wrong option.
        pvg::cli::PrintError(name + ": " + e.what());
        return pvg::cli::ExitBadInput;
      }
      catch (const std::exception& e)
      {
        pvg::cli::PrintError(name + ": internal error: " + e.what());
        return pvg::cli::ExitFailure;
      }
    }
  }
  pvg::cli::PrintError("unknown command '" + name + "' (see 'pvg --help')");
  return pvg::cli::ExitBadInput;
}
