// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgError.h"

namespace pvg
{
Error::Error(const std::string& message)
  : std::runtime_error(message)
{
}

InputError::InputError(const std::string& message)
  : Error(message)
{
}

std::string OneLine(const std::string& message)
{
  std::string line;
  line.reserve(message.size());
  for (char c : message)
  {
    if (c == '\n' || c == '\r')
    {
      if (!line.empty() && line.back() != ' ')
      {
        line += "; ";
      }
    }
    else
    {
      line += c;
    }
  }
  while (!line.empty() && (line.back() == ' ' || line.back() == ';'))
  {
    line.pop_back();
  }
  return line;
}
}
