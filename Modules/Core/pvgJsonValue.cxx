// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgJsonValue.h"

#include "pvgError.h"

#include <cmath>

namespace pvg
{
nlohmann::json ParseJson(const std::string& text, const std::string& source)
{
  try
  {
    return nlohmann::json::parse(text);
  }
  catch (const nlohmann::json::parse_error& e)
  {
    throw InputError(source + ": not valid JSON (syntax error at byte " + std::to_string(e.byte) +
                     ")");
  }
  catch (const nlohmann::json::out_of_range&)
  {
    // nlohmann's out_of_range.406: a number such as 1e999 that no double holds.
    throw InputError(source + ": not valid JSON (a number is too large for a double)");
  }
  catch (const nlohmann::json::exception& e)
  {
    throw InputError(source + ": not valid JSON (" + OneLine(e.what()) + ")");
  }
}

double JsonReal(const nlohmann::json& value, const std::string& source, const std::string& field,
                double limit)
{
  if (!value.is_number())
  {
    throw InputError(source + ": field '" + field + "' must be a number");
  }
  const double x = value.get<double>();
  if (!std::isfinite(x) || std::fabs(x) > limit)
  {
    char bound[32];
    std::snprintf(bound, sizeof(bound), "%g", limit);
    throw InputError(source + ": field '" + field +
                     "' must be a finite number of magnitude at most " + bound);
  }
  return x;
}

long long JsonInteger(const nlohmann::json& value, const std::string& source,
                      const std::string& field, long long lo, long long hi)
{
  const std::string expected =
    "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (value.is_number_unsigned())
  {
    const auto u = value.get<unsigned long long>();
    if (hi < 0 || u > static_cast<unsigned long long>(hi) || static_cast<long long>(u) < lo)
    {
      throw InputError(source + ": field '" + field + "' " + expected);
    }
    return static_cast<long long>(u);
  }
  if (value.is_number_integer())
  {
    const auto i = value.get<long long>();
    if (i < lo || i > hi)
    {
      throw InputError(source + ": field '" + field + "' " + expected);
    }
    return i;
  }
  if (value.is_number_float())
  {
    const double x = value.get<double>();
    if (std::isfinite(x) && x == std::floor(x) && x >= static_cast<double>(lo) &&
        x <= static_cast<double>(hi))
    {
      return static_cast<long long>(x);
    }
  }
  throw InputError(source + ": field '" + field + "' " + expected);
}
}
