// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgError.h
 * @brief Exceptions of PVG's plain C++ cores.
 *
 * The cores throw; the VTK filters catch and turn the message into vtkErrorMacro and an empty
 * output; the CLI prints the message as its one line on stderr and exits 2. A message is one
 * line that names the file or field and the problem, so that it can be shown as it is.
 */
#ifndef pvgError_h
#define pvgError_h

#include "PVGCoreModule.h"

#include <stdexcept>
#include <string>

namespace pvg
{
/// Base of every error PVG reports to a person.
class PVGCORE_EXPORT Error : public std::runtime_error
{
public:
  explicit Error(const std::string& message);
};

/// Bad input: a malformed file, a field of the wrong type, a stroke that cannot be used.
class PVGCORE_EXPORT InputError : public Error
{
public:
  explicit InputError(const std::string& message);
};

/// Collapses a message to one line (newlines become "; "), as the CLI and status bar show it.
PVGCORE_EXPORT std::string OneLine(const std::string& message);

/**
 * Runs `action`; returns true and clears `message` if it succeeds, or returns false with the
 * one-line message of the pvg::Error it threw. How the VTK classes turn the cores' exceptions
 * into a boolean and GetErrorMessage().
 */
template<typename Action>
bool CaptureError(Action&& action, std::string& message)
{
  try
  {
    action();
    message.clear();
    return true;
  }
  catch (const Error& e)
  {
    message = OneLine(e.what());
    return false;
  }
}
}

#endif
