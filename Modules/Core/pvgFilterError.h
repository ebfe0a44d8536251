// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgFilterError.h
 * @brief VTK's error convention for PVG's filters, in one place.
 *
 * A PVG filter's RequestData runs its plain C++ core through pvg::RunRequest (or reports a
 * failed input check with pvg::FailRequest). When the core throws pvg::Error, the helper
 *  - stores the one-line message where the filter's GetErrorMessage() reads it,
 *  - raises vtkErrorMacro on the filter: an ErrorEvent for its observers (the CLI, the
 *    studio), VTK's output window otherwise; with vtkObject's global warning display off,
 *    observers still get the ErrorEvent and nothing is printed,
 *  - empties every output of the request, and
 *  - makes RequestData return 0, so that the executive stops the request: a filter
 *    downstream of the failed one is not executed (vtkDemandDrivenPipeline does not run an
 *    algorithm whose upstream REQUEST_DATA failed).
 * The failed outputs are not marked as generated (DATA_NOT_GENERATED), so a later Update runs
 * the filter again, and fails again until its input is fixed, rather than handing the empty
 * output downstream as up to date.
 *
 * Applications observe the errors with pvg::FilterErrorObserver (below), which keeps the first
 * message without VTK's "ERROR: In file, line" preamble.
 */
#ifndef pvgFilterError_h
#define pvgFilterError_h

#include "PVGCoreModule.h"
#include "pvgError.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkAlgorithm;
class vtkInformationVector;
class vtkObject;

namespace pvg
{
class ErrorCollector;

/**
 * Reports a failed request the VTK way: `message` = OneLine(text), vtkErrorMacro on `filter`,
 * every data object in `outputs` initialised (outputs may be null). Returns 0, the value
 * RequestData returns.
 */
PVGCORE_EXPORT int FailRequest(vtkAlgorithm* filter, vtkInformationVector* outputs,
                               std::string& message, const std::string& text);

/**
 * Runs `core` (a callable) inside RequestData. Returns 1 and clears `message` when it
 * succeeds; when it throws pvg::Error, returns FailRequest(filter, outputs, message, what).
 */
template<typename Core>
int RunRequest(vtkAlgorithm* filter, vtkInformationVector* outputs, std::string& message,
               Core&& core)
{
  try
  {
    core();
    message.clear();
    return 1;
  }
  catch (const Error& e)
  {
    return FailRequest(filter, outputs, message, e.what());
  }
}

/**
 * Observes ErrorEvent on VTK objects while it lives, as an application does: nothing goes to
 * VTK's output window, and the first error is kept as one line. Throw() rethrows it as a
 * pvg::InputError, prefixed with the given context (a file name) when there is one.
 */
class PVGCORE_EXPORT FilterErrorObserver
{
public:
  FilterErrorObserver();
  explicit FilterErrorObserver(vtkObject* object);
  ~FilterErrorObserver();
  FilterErrorObserver(const FilterErrorObserver&) = delete;
  FilterErrorObserver& operator=(const FilterErrorObserver&) = delete;

  /// Observes one more object (at most 8); for an algorithm, its executive too, which reports
  /// "returned failure for request" after a failed RequestData (the algorithm's own message,
  /// raised first, is the one kept).
  void Observe(vtkObject* object);
  /// Whether an ErrorEvent was seen.
  bool HasError() const;
  /// The first error, one line, without VTK's preamble ("" when none).
  std::string Message() const;
  /// Forgets what was seen.
  void Clear();
  /// Throws pvg::InputError("context: message") (or just the message) if an error was seen.
  void ThrowIfError(const std::string& context = std::string()) const;

private:
  vtkSmartPointer<ErrorCollector> Collector;
  void Add(vtkObject* object);
  vtkSmartPointer<vtkObject> Objects[16];
  unsigned long Tags[16] = {};
  int Count = 0;
};
}

#endif
