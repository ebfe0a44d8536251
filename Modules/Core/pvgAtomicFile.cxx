// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgAtomicFile.h"

#include "pvgError.h"

#include <array>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>

#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace pvg
{
namespace
{
// --- temporaries a signal handler can remove ------------------------------------------------
// Fixed storage, so that the handler touches no allocator: unlink() and raise() only.
constexpr int SlotCount = 256;
constexpr std::size_t PathBytes = 4096;
char SlotPaths[SlotCount][PathBytes];
std::atomic<int> SlotStates[SlotCount]; // 0 free, 1 being filled, 2 holds a path

extern "C" void RemoveTemporariesAndDie(int signal)
{
  for (int i = 0; i < SlotCount; ++i)
  {
    if (SlotStates[i].load() == 2)
    {
      ::unlink(SlotPaths[i]);
    }
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void InstallSignalHandlers()
{
  static std::once_flag once;
  std::call_once(once, [] {
    for (int signal : { SIGINT, SIGTERM, SIGHUP })
    {
      struct sigaction current;
      // Only where nobody else handles the signal (Python turns SIGINT into an exception,
      // which unwinds and removes the temporaries through the destructors).
      if (::sigaction(signal, nullptr, &current) == 0 && current.sa_handler == SIG_DFL)
      {
        struct sigaction action;
        std::memset(&action, 0, sizeof(action));
        action.sa_handler = RemoveTemporariesAndDie;
        sigemptyset(&action.sa_mask);
        ::sigaction(signal, &action, nullptr);
      }
    }
  });
}

int ClaimSlot(const std::string& path)
{
  if (path.size() >= PathBytes)
  {
    return -1;
  }
  for (int i = 0; i < SlotCount; ++i)
  {
    int expected = 0;
    if (SlotStates[i].compare_exchange_strong(expected, 1))
    {
      std::memcpy(SlotPaths[i], path.c_str(), path.size() + 1);
      SlotStates[i].store(2);
      return i;
    }
  }
  return -1; // more than 256 files at once: still written, but not removed on a signal
}

void ReleaseSlot(int slot)
{
  if (slot >= 0)
  {
    SlotStates[slot].store(0);
  }
}

// The part of a file name from its first dot on (".nii.gz"), kept so writers see the format.
std::string Extensions(const fs::path& path)
{
  const std::string name = path.filename().string();
  const auto dot = name.find('.', 1);
  return dot == std::string::npos ? std::string() : name.substr(dot);
}

std::atomic<unsigned> Counter{ 0 };
std::mutex TransactionMutex;
OutputTransaction* Open = nullptr;

// The process id in a PVG temporary's name (".x.pvg-tmp-PID-N.ext", ".x.pvg-bak-PID-N"), or 0.
long ParsePid(const std::string& name, const std::string& marker)
{
  const auto at = name.find(marker);
  if (name.empty() || name[0] != '.' || at == std::string::npos)
  {
    return 0;
  }
  std::size_t i = at + marker.size();
  long pid = 0;
  std::size_t digits = 0;
  for (; i < name.size() && std::isdigit(static_cast<unsigned char>(name[i])) && digits < 10;
       ++i, ++digits)
  {
    pid = pid * 10 + (name[i] - '0');
  }
  return digits > 0 && i < name.size() && name[i] == '-' ? pid : 0;
}

bool ProcessIsGone(long pid)
{
  return pid > 0 && pid != static_cast<long>(::getpid()) &&
    ::kill(static_cast<pid_t>(pid), 0) == -1 && errno == ESRCH;
}

void CleanFolderOnce(const fs::path& folder)
{
  static std::mutex mutex;
  static std::set<std::string> cleaned;
  std::error_code ec;
  const std::string key = fs::absolute(folder, ec).lexically_normal().string();
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!cleaned.insert(key).second)
    {
      return;
    }
  }
  RemoveStaleTemporaries(folder.string());
}
}

// --- AtomicFile ------------------------------------------------------------------------------
// The temporary may also be a folder the caller creates and fills (a DICOM series, the pieces
// of `pvg cut`): it is committed, staged and removed whole, like a file. A signal handler can
// only unlink files: a staged folder a killed process left is removed as stale on the next
// write into its folder (RemoveStaleTemporaries).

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
  InstallSignalHandlers();
  CleanFolderOnce(folder);
  const std::string stem = target.filename().string().substr(
    0, target.filename().string().size() - Extensions(target).size());
  this->Temporary = (folder /
                     ("." + stem + ".pvg-tmp-" + std::to_string(::getpid()) + "-" +
                      std::to_string(Counter++) + Extensions(target)))
                      .string();
  this->Slot = ClaimSlot(this->Temporary);
}

AtomicFile::~AtomicFile()
{
  if (!this->Committed)
  {
    std::error_code ec;
    fs::remove_all(this->Temporary, ec); // a file, or a folder staged whole (a DICOM series)
    ReleaseSlot(this->Slot);
  }
}

void AtomicFile::Commit()
{
  std::error_code ec;
  const bool folder = fs::is_directory(this->Temporary, ec);
  if (folder ? fs::is_empty(this->Temporary, ec)
             : !fs::exists(this->Temporary, ec) || fs::file_size(this->Temporary, ec) == 0)
  {
    throw Error(this->Target + ": nothing was written");
  }
  {
    std::lock_guard<std::mutex> lock(TransactionMutex);
    if (Open)
    {
      Open->Stage(this->Temporary, this->Target, this->Slot);
      this->Committed = true;
      return;
    }
  }
  fs::rename(this->Temporary, this->Target, ec);
  if (ec)
  {
    throw Error(this->Target + ": cannot write (" + ec.message() + ")");
  }
  ReleaseSlot(this->Slot);
  this->Committed = true;
}

// --- OutputTransaction -----------------------------------------------------------------------

struct OutputTransaction::Entry
{
  std::string Temporary;
  std::string Destination;
  std::string Backup; ///< a hard link to the file the destination held, while committing
  int Slot = -1;
  bool Renamed = false;
};

OutputTransaction::OutputTransaction()
{
  std::lock_guard<std::mutex> lock(TransactionMutex);
  if (Open)
  {
    throw Error("internal: an output transaction is already open");
  }
  Open = this;
}

OutputTransaction::~OutputTransaction()
{
  {
    std::lock_guard<std::mutex> lock(TransactionMutex);
    Open = nullptr;
  }
  if (!this->Committed)
  {
    for (const auto& entry : this->Entries)
    {
      std::error_code ec;
      fs::remove_all(entry->Temporary, ec);
      ReleaseSlot(entry->Slot);
    }
  }
}

OutputTransaction* OutputTransaction::Current()
{
  std::lock_guard<std::mutex> lock(TransactionMutex);
  return Open;
}

std::vector<std::string> OutputTransaction::Staged() const
{
  std::vector<std::string> names;
  for (const auto& entry : this->Entries)
  {
    names.push_back(entry->Destination);
  }
  return names;
}

void OutputTransaction::Stage(const std::string& temporary, const std::string& destination,
                              int slot)
{
  // Written twice in one command: the later file wins.
  for (auto& entry : this->Entries)
  {
    if (entry->Destination == destination)
    {
      std::error_code ec;
      fs::remove_all(entry->Temporary, ec);
      ReleaseSlot(entry->Slot);
      entry->Temporary = temporary;
      entry->Slot = slot;
      return;
    }
  }
  auto entry = std::make_unique<Entry>();
  entry->Temporary = temporary;
  entry->Destination = destination;
  entry->Slot = slot;
  this->Entries.push_back(std::move(entry));
}

void OutputTransaction::Commit()
{
  std::error_code ec;
  // Keep what each destination holds under a second name (a hard link: the destination
  // never disappears), so that a failure part-way can put every file back.
  for (auto& entry : this->Entries)
  {
    const fs::path destination(entry->Destination);
    if (fs::exists(destination, ec))
    {
      const fs::path folder =
        destination.parent_path().empty() ? fs::path(".") : destination.parent_path();
      entry->Backup = (folder /
                       ("." + destination.filename().string() + ".pvg-bak-" +
                        std::to_string(::getpid()) + "-" + std::to_string(Counter++)))
                        .string();
      if (::link(entry->Destination.c_str(), entry->Backup.c_str()) != 0)
      {
        entry->Backup.clear(); // no hard links here: the old file cannot be restored
      }
    }
  }
  std::string failure;
  for (auto& entry : this->Entries)
  {
    fs::rename(entry->Temporary, entry->Destination, ec);
    if (ec)
    {
      failure = entry->Destination + ": cannot write (" + ec.message() + ")";
      break;
    }
    entry->Renamed = true;
  }
  for (auto& entry : this->Entries)
  {
    std::error_code ignored;
    if (!failure.empty())
    {
      if (entry->Renamed)
      {
        if (!entry->Backup.empty())
        {
          fs::rename(entry->Backup, entry->Destination, ignored);
        }
        else
        {
          fs::remove_all(entry->Destination, ignored); // new here: a file or a staged folder
        }
      }
      else
      {
        fs::remove_all(entry->Temporary, ignored);
      }
    }
    if (!entry->Backup.empty())
    {
      fs::remove(entry->Backup, ignored);
    }
    ReleaseSlot(entry->Slot);
  }
  this->Committed = true;
  if (!failure.empty())
  {
    throw Error(failure + "; no output was changed");
  }
}

// --- helpers ---------------------------------------------------------------------------------

int RemoveStaleTemporaries(const std::string& folder)
{
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
  {
    const std::string name = it->path().filename().string();
    std::error_code ignored;
    if (ProcessIsGone(ParsePid(name, ".pvg-tmp-")))
    {
      removed += fs::remove_all(it->path(), ignored) > 0 ? 1 : 0;
    }
    else if (ProcessIsGone(ParsePid(name, ".pvg-bak-")))
    {
      // A process died while committing: the backup is the file as it was.
      const std::string original = name.substr(1, name.find(".pvg-bak-") - 1);
      const fs::path destination = it->path().parent_path() / original;
      if (!fs::exists(destination, ignored))
      {
        fs::rename(it->path(), destination, ignored);
      }
      else
      {
        fs::remove(it->path(), ignored);
      }
      ++removed;
    }
  }
  return removed;
}

bool SameFile(const std::string& a, const std::string& b)
{
  struct stat sa, sb;
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
    sa.st_ino == sb.st_ino;
}

void WriteTextFile(const std::string& path, const std::string& text)
{
  AtomicFile file(path);
  {
    std::ofstream out(file.TemporaryPath(), std::ios::binary);
    out << text;
    out.flush();
    out.close();
    // A full disk shows as a failed stream (or a short file when the error came late).
    std::error_code ec;
    if (!out || fs::file_size(file.TemporaryPath(), ec) != text.size() || ec)
    {
      throw Error(path + ": cannot write (disk full or not writable)");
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
  const fs::file_status status = fs::status(path, ec);
  if (!ec && (status.type() == fs::file_type::character || status.type() == fs::file_type::block))
  {
    throw InputError(path + ": is a device, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw InputError(path + ": cannot open the file");
  }
  // Read at most one byte past the limit: a pipe or a growing file cannot run away.
  std::string text;
  std::array<char, 1 << 16> buffer;
  while (in.read(buffer.data(), buffer.size()) || in.gcount() > 0)
  {
    text.append(buffer.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > MaximumTextFileBytes)
    {
      throw InputError(path + ": larger than the limit of 256 MiB for a text file");
    }
  }
  if (in.bad())
  {
    throw InputError(path + ": cannot read the file");
  }
  return text;
}
}
