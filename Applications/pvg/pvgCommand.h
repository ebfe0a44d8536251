// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgCommand.h
 * @brief Subcommands of the `pvg` command-line tool and how they register.
 *
 * Each subcommand lives in its own pvg<Name>Command.cxx and registers itself with a static
 * pvg::cli::Registration. A command returns the process exit code: 0 on success, 2 on bad
 * input (after printing one line on stderr), 1 on an internal failure.
 */
#ifndef pvgCommand_h
#define pvgCommand_h

#include <functional>
#include <string>
#include <vector>

namespace pvg
{
namespace cli
{
using Arguments = std::vector<std::string>;

struct Command
{
  std::string Name;
  std::string Summary; ///< one line for `pvg --help`
  std::string Usage;   ///< full usage text for `pvg NAME --help`
  std::function<int(const Arguments&)> Run;
};

/// All registered commands, sorted by name.
std::vector<Command>& Commands();

struct Registration
{
  explicit Registration(Command command);
};

/// Exit codes.
constexpr int ExitSuccess = 0;
constexpr int ExitFailure = 1;
constexpr int ExitBadInput = 2;
}
}

#endif
