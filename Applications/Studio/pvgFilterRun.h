// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgFilterRun.h
 * @brief Runs the VTK filters of a workflow: busy cursor, stage and progress, error message.
 *
 * A pvg::FilterRun observes the filters it is given (vtkCommand::ErrorEvent, WarningEvent and
 * ProgressEvent). update() runs one synchronously behind a busy cursor; while it runs, the
 * host's status bar shows the filter's GetProgressText() (the stage it reports) and its
 * progress. It fails with the one-line message of the filter's vtkErrorMacro: VTK's error
 * convention (RequestData returns 0 and raises the error) is the signal, not an empty output.
 * The observed messages stay off the terminal; the workflow reports them itself.
 */
#ifndef pvgFilterRun_h
#define pvgFilterRun_h

#include <QString>

#include <vtkNew.h>

#include <functional>

class vtkAlgorithm;
class vtkCallbackCommand;
class vtkObject;

namespace pvg
{
class StudioHost;

class FilterRun
{
public:
  FilterRun();
  ~FilterRun();
  FilterRun(const FilterRun&) = delete;
  FilterRun& operator=(const FilterRun&) = delete;

  /// Observes a filter's errors, warnings and progress, and its executive's errors (once per
  /// filter, before update()).
  void watch(vtkAlgorithm* filter);
  /// Observes an object's errors and warnings only (a stroke that loads, ...).
  void watchErrors(vtkObject* object);

  /**
   * Updates `filter` behind a busy cursor, showing its stage and progress through `host` (may
   * be null). False and `error` = "`what`: message" when the filter raised an error, or when
   * `ownMessage` (a filter's own error getter, may be empty) returns a non-empty message.
   */
  bool update(vtkAlgorithm* filter, StudioHost* host, const QString& what, QString* error,
              const std::function<QString()>& ownMessage = {});

  /// The message of the first error observed since the last update() began ("" if none).
  const QString& lastError() const { return this->LastError; }
  /// Forgets the last error (before an object's own call that may raise one).
  void clearError() { this->LastError.clear(); }

  /// The message part of the text VTK passes with ErrorEvent ("ERROR: In f, line n\n
  /// vtkClass (0x...): message\n\n" -> "message").
  static QString MessageOf(const char* eventText);

private:
  static void OnEvent(vtkObject* caller, unsigned long event, void* clientData, void* callData);

  vtkNew<vtkCallbackCommand> Observer;
  StudioHost* Host = nullptr; // while update() runs
  QString LastError;
};
}

#endif
