/**
 * @file pvgAtomicFile.h
 * @brief Write files so that a failure never leaves a half-written file behind.
 *
 * Everything PVG writes goes to a temporary name in the destination's folder and is renamed
 * over the destination only once complete (rename is atomic within one file system).
 */
#ifndef pvgAtomicFile_h
#define pvgAtomicFile_h

#include "PVGCoreModule.h"

#include <string>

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

  /// Renames the temporary file over the destination. Throws pvg::Error when the temporary
  /// file is missing or empty, or the rename fails.
  void Commit();

private:
  std::string Target;
  std::string Temporary;
  bool Committed = false;
};

/// Writes text to a file atomically. Throws pvg::Error naming the file on failure.
PVGCORE_EXPORT void WriteTextFile(const std::string& path, const std::string& text);

/// Reads a whole text file. Throws pvg::InputError naming the file when it cannot be read.
PVGCORE_EXPORT std::string ReadTextFile(const std::string& path);
}

#endif
