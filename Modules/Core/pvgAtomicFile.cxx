#include "pvgAtomicFile.h"

#include "pvgError.h"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace fs = std::filesystem;

namespace pvg
{
namespace
{
// The part of a file name from its first dot on (".nii.gz"), kept so writers see the format.
std::string Extensions(const fs::path& path)
{
  const std::string name = path.filename().string();
  const auto dot = name.find('.', 1);
  return dot == std::string::npos ? std::string() : name.substr(dot);
}
}

AtomicFile::AtomicFile(const std::string& destination)
  : Target(destination)
{
  const fs::path target(destination);
  fs::path folder = target.parent_path();
  if (folder.empty())
  {
    folder = ".";
  }
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
  {
    throw Error(destination + ": folder " + folder.string() + " does not exist");
  }
  static std::atomic<unsigned> counter{ 0 };
  const std::string stem = target.filename().string().substr(
    0, target.filename().string().size() - Extensions(target).size());
  this->Temporary = (folder / ("." + stem + ".pvg-tmp-" + std::to_string(::getpid()) + "-" +
                       std::to_string(counter++) + Extensions(target)))
                      .string();
}

AtomicFile::~AtomicFile()
{
  if (!this->Committed)
  {
    std::error_code ec;
    fs::remove(this->Temporary, ec);
  }
}

void AtomicFile::Commit()
{
  std::error_code ec;
  if (!fs::exists(this->Temporary, ec) || fs::file_size(this->Temporary, ec) == 0)
  {
    throw Error(this->Target + ": nothing was written");
  }
  fs::rename(this->Temporary, this->Target, ec);
  if (ec)
  {
    throw Error(this->Target + ": cannot write (" + ec.message() + ")");
  }
  this->Committed = true;
}

void WriteTextFile(const std::string& path, const std::string& text)
{
  AtomicFile file(path);
  {
    std::ofstream out(file.TemporaryPath(), std::ios::binary);
    out << text;
    out.close();
    if (!out)
    {
      throw Error(path + ": cannot write");
    }
  }
  file.Commit();
}

std::string ReadTextFile(const std::string& path)
{
  std::error_code ec;
  if (fs::is_directory(path, ec))
  {
    throw InputError(path + ": is a folder, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw InputError(path + ": cannot open the file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
}
