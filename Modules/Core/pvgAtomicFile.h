// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgAtomicFile.h
 * @brief Write files so that a failure never leaves a half-written file behind, and a command's
 * outputs all or none.
 *
 * Everything PVG writes goes to a temporary name in the destination's folder
 * (".NAME.pvg-tmp-PID-N.EXT") and is renamed over the destination only once complete (rename
 * is atomic within one file system). Within an OutputTransaction (what the `pvg` command
 * opens around every subcommand), committing a file only stages it: the transaction renames
 * every staged file at its end, keeping a link to each file it replaces so that a failure
 * part-way puts them all back, or removes every temporary when the command failed.
 * Temporaries are removed on SIGINT, SIGTERM and SIGHUP, and those a dead process left behind
 * are removed the next time PVG writes into that folder.
 */
#ifndef pvgAtomicFile_h
#define pvgAtomicFile_h

#include "PVGCoreModule.h"

#include <memory>
#include <string>
#include <vector>

namespace pvg
{
/**
 * A temporary file beside a destination. Write to TemporaryPath(), then Commit(); if the
 * object is destroyed without Commit() the temporary file is removed and the destination is
 * untouched.
 */
class PVGCORE_EXPORT AtomicFile
{
public:
  /// Throws pvg::Error if the destination's folder does not exist.
  explicit AtomicFile(const std::string& destination);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The name to write to. It keeps the destination's extensions (".nii.gz" stays), so
  /// writers that choose their format by extension still work.
  const std::string& TemporaryPath() const { return this->Temporary; }
  const std::string& Destination() const { return this->Target; }

  /// Renames the temporary file over the destination, or, within an OutputTransaction,
  /// hands it to the transaction. Throws pvg::Error when the temporary file is missing or
  /// empty, or the rename fails.
  void Commit();

private:
  std::string Target;
  std::string Temporary;
  int Slot = -1;
  bool Committed = false;
};

/**
 * The outputs of one command, written all or nothing. While a transaction is open (one per
 * process at a time), AtomicFile::Commit stages files into it. Commit() renames them all, or
 * none: should one rename fail, the files already replaced are restored. Destroying an
 * uncommitted transaction removes every staged temporary.
 */
class PVGCORE_EXPORT OutputTransaction
{
public:
  OutputTransaction();
  ~OutputTransaction();
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;

  /// Renames every staged file over its destination. Throws pvg::Error naming the file that
  /// could not be committed, after putting back every destination it had replaced.
  void Commit();
  /// The destinations staged so far.
  std::vector<std::string> Staged() const;

  /// The open transaction, or nullptr.
  static OutputTransaction* Current();

private:
  friend class AtomicFile;
  struct Entry;
  void Stage(const std::string& temporary, const std::string& destination, int slot);
  std::vector<std::unique_ptr<Entry>> Entries;
  bool Committed = false;
};

/// Removes the temporaries (".NAME.pvg-tmp-PID-N...") that processes no longer running left
/// in `folder`. AtomicFile does this once per folder; returns how many were removed.
PVGCORE_EXPORT int RemoveStaleTemporaries(const std::string& folder);

/// Whether two paths name the same existing file (same device and inode).
PVGCORE_EXPORT bool SameFile(const std::string& a, const std::string& b);

/// Writes text to a file atomically. Throws pvg::Error naming the file on failure (a full
/// disk included).
PVGCORE_EXPORT void WriteTextFile(const std::string& path, const std::string& text);

/// The largest text file PVG reads (JSON formats): 256 MiB.
constexpr std::size_t MaximumTextFileBytes = std::size_t(256) << 20;

/// Reads a whole text file of at most MaximumTextFileBytes. Throws pvg::InputError naming the
/// file when it cannot be read, is a folder or device, or is larger.
PVGCORE_EXPORT std::string ReadTextFile(const std::string& path);
}

#endif
