// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgVTKErrorCatcher.h
 * @brief Internal to PVG::Core's IO: turns what VTK readers and writers report into a message.
 *
 * VTK's readers report a bad file with vtkErrorMacro (printed on stderr) and an empty output.
 * An ErrorCatcher observes ErrorEvent and WarningEvent on an object for its lifetime, so that
 * nothing is printed and the first error can be rethrown as one line. Some libraries under the
 * readers (MetaIO, NrrdIO, VTK's PLY code) print on stderr directly: QuietStderr holds those
 * back while a file is read. Not installed.
 */
#ifndef pvgVTKErrorCatcher_h
#define pvgVTKErrorCatcher_h

#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <string>

class vtkObject;
class vtkXMLReader;

namespace pvg
{
/// Collects the messages of the ErrorEvent and WarningEvent it observes.
class ErrorCollector : public vtkCommand
{
public:
  static ErrorCollector* New();
  void Execute(vtkObject* caller, unsigned long event, void* callData) override;

  /// The first error without VTK's "ERROR: In file, line N / class (0x...):" preamble.
  std::string FirstError;
  bool HasError = false;
  /// The first warning that reports an error (VTK's legacy reader warns "Error reading ...").
  std::string FirstErrorWarning;

protected:
  ErrorCollector() = default;
};

/// Observes one VTK object's errors and warnings while it lives.
class ErrorCatcher
{
public:
  explicit ErrorCatcher(vtkObject* object);
  /// Also catches the XML parser's errors of a VTK XML reader.
  explicit ErrorCatcher(vtkXMLReader* reader);
  ~ErrorCatcher();
  ErrorCatcher(const ErrorCatcher&) = delete;
  ErrorCatcher& operator=(const ErrorCatcher&) = delete;

  /// Whether an error, or a warning that reports one, was seen.
  bool HasError() const
  {
    return this->Collector->HasError || !this->Collector->FirstErrorWarning.empty();
  }
  /// The first error, one line ("" when none).
  const std::string& Message() const
  {
    return this->Collector->HasError ? this->Collector->FirstError
                                     : this->Collector->FirstErrorWarning;
  }

private:
  vtkSmartPointer<vtkObject> Object;
  vtkNew<ErrorCollector> Collector;
  unsigned long ErrorTag = 0;
  unsigned long WarningTag = 0;
  bool IsXMLReader = false;
};

/**
 * Captures the process's stderr while it lives (nested uses share one capture), so that a
 * library's own complaints about a bad file do not add lines to PVG's one-line report, and
 * so that those complaints can be read: some libraries (MetaIO, VTK's PLY code) say a file
 * is truncated only there. Set PVG_DEBUG_IO=1 in the environment to let them through.
 */
class QuietStderr
{
public:
  QuietStderr();
  ~QuietStderr();
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

  /// What was printed on stderr since the outermost QuietStderr began ("" if not captured).
  std::string Text() const;
};

/// VTK's message without its preamble, on one line.
std::string CleanVTKMessage(const std::string& message);
}

#endif
