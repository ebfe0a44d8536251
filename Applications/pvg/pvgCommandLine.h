// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgCommandLine.h
 * @brief A small parser for `pvg` subcommand arguments: positionals and --options.
 *
 * Options are declared with whether they take a value; `--name value` and `--name=value` are
 * both accepted. Unknown options, missing values and wrong positional counts raise
 * pvg::InputError with a one-line message naming the option.
 */
#ifndef pvgCommandLine_h
#define pvgCommandLine_h

#include "pvgCommand.h"

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace pvg
{
namespace cli
{
/// What an output option writes; its file name must end in an extension of that kind.
enum class OutputKind
{
  Volume, ///< .nii, .nii.gz, .nrrd, .mha, .vti, .vtk
  Mesh,   ///< .vtp, .stl, .obj, .ply, .off
  Json,   ///< .json
  Png     ///< .png
};

struct OutputOption
{
  std::string Option; ///< without the dashes, e.g. "mask"
  OutputKind Kind;
};

class ParsedArguments
{
public:
  /// `valued` options take a value, `flags` do not. Throws pvg::InputError.
  ParsedArguments(const Arguments& args, const std::set<std::string>& valued,
                  const std::set<std::string>& flags);

  const std::vector<std::string>& Positionals() const { return this->Positional; }
  bool Has(const std::string& option) const;
  /// The last value of an option given several times (or its only value).
  std::optional<std::string> Value(const std::string& option) const;
  /// Every value of an option, in the order given (`--add A --add B`).
  std::vector<std::string> Values(const std::string& option) const;
  /// The value parsed as a number; throws pvg::InputError naming the option if it is not one.
  std::optional<double> Number(const std::string& option) const;
  /// "WxH" parsed into two positive integers; throws pvg::InputError otherwise.
  std::optional<std::pair<int, int>> Size(const std::string& option) const;
  bool WantsHelp() const { return this->Help; }

  /**
   * Checks a command's outputs before any work: each given output's extension fits its
   * kind, its folder exists, no two outputs name one file, and no output is the same file
   * (device and inode) as any positional or other option's value, so an input is never
   * overwritten. Throws pvg::InputError naming the option.
   */
  void CheckOutputs(const std::vector<OutputOption>& outputs) const;

  /// Throws pvg::InputError unless the number of positionals lies in [min, max].
  void ExpectPositionals(std::size_t min, std::size_t max, const std::string& what) const;

private:
  std::vector<std::string> Positional;
  std::map<std::string, std::vector<std::string>> Given;
  std::set<std::string> Flags;
  bool Help = false;
};

/// Prints "pvg: MESSAGE" on stderr as one line.
void PrintError(const std::string& message);

/// A default for a usage text, as the options struct holds it (32, 0.003, 100000000).
std::string DefaultText(double value);
}
}

#endif
