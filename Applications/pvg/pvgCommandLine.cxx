#include "pvgCommandLine.h"

#include "pvgError.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace pvg
{
namespace cli
{
ParsedArguments::ParsedArguments(const Arguments& args, const std::set<std::string>& valued,
  const std::set<std::string>& flags)
{
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help")
    {
      this->Help = true;
      continue;
    }
    if (a.size() > 2 && a.compare(0, 2, "--") == 0)
    {
      std::string name = a.substr(2);
      std::optional<std::string> inlineValue;
      const auto eq = name.find('=');
      if (eq != std::string::npos)
      {
        inlineValue = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      if (valued.count(name))
      {
        if (inlineValue)
        {
          this->Given[name].push_back(*inlineValue);
        }
        else if (i + 1 < args.size())
        {
          this->Given[name].push_back(args[++i]);
        }
        else
        {
          throw InputError("option --" + name + " needs a value");
        }
      }
      else if (flags.count(name))
      {
        if (inlineValue)
        {
          throw InputError("option --" + name + " takes no value");
        }
        this->Flags.insert(name);
      }
      else
      {
        throw InputError("unknown option --" + name);
      }
      continue;
    }
    this->Positional.push_back(a);
  }
}

bool ParsedArguments::Has(const std::string& option) const
{
  return this->Flags.count(option) || this->Given.count(option);
}

std::optional<std::string> ParsedArguments::Value(const std::string& option) const
{
  const auto it = this->Given.find(option);
  if (it == this->Given.end())
  {
    return std::nullopt;
  }
  return it->second.back();
}

std::vector<std::string> ParsedArguments::Values(const std::string& option) const
{
  const auto it = this->Given.find(option);
  return it == this->Given.end() ? std::vector<std::string>() : it->second;
}

std::optional<double> ParsedArguments::Number(const std::string& option) const
{
  const auto value = this->Value(option);
  if (!value)
  {
    return std::nullopt;
  }
  char* end = nullptr;
  const double number = std::strtod(value->c_str(), &end);
  if (value->empty() || *end != '\0' || !std::isfinite(number))
  {
    throw InputError("option --" + option + " needs a number, not '" + *value + "'");
  }
  return number;
}

std::optional<std::pair<int, int>> ParsedArguments::Size(const std::string& option) const
{
  const auto value = this->Value(option);
  if (!value)
  {
    return std::nullopt;
  }
  const auto x = value->find('x');
  char* end1 = nullptr;
  char* end2 = nullptr;
  if (x != std::string::npos && x > 0 && x + 1 < value->size())
  {
    const std::string w = value->substr(0, x), h = value->substr(x + 1);
    const long width = std::strtol(w.c_str(), &end1, 10);
    const long height = std::strtol(h.c_str(), &end2, 10);
    if (*end1 == '\0' && *end2 == '\0' && width > 0 && height > 0 && width <= 16384 &&
      height <= 16384)
    {
      return std::make_pair(static_cast<int>(width), static_cast<int>(height));
    }
  }
  throw InputError("option --" + option + " needs a size WxH (e.g. 800x600), not '" + *value + "'");
}

void ParsedArguments::ExpectPositionals(std::size_t min, std::size_t max, const std::string& what) const
{
  if (this->Positional.size() < min)
  {
    throw InputError("missing " + what);
  }
  if (this->Positional.size() > max)
  {
    throw InputError("unexpected argument '" + this->Positional[max] + "'");
  }
}

void PrintError(const std::string& message)
{
  std::cerr << "pvg: " << OneLine(message) << std::endl;
}

std::string DefaultText(double value)
{
  std::ostringstream text;
  text.precision(12);
  text << value;
  return text.str();
}
}
}
