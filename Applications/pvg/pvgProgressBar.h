// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgProgressBar.h
 * @brief A progress bar on stderr for long `pvg` commands, drawn only when stderr is a
 *        terminal (Documentation/architecture.md, "Progress": the CLI draws a progress bar when it
 * writes to a terminal).
 */
#ifndef pvgProgressBar_h
#define pvgProgressBar_h

#include <string>

class vtkAlgorithm;

namespace pvg
{
namespace cli
{
class ProgressBar
{
public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Shows an algorithm's ProgressEvent while it runs.
  void Watch(vtkAlgorithm* algorithm);
  void Update(double fraction);
  /// Clears the bar's line.
  void Done();

private:
  std::string Label;
  bool Enabled;
  int Drawn = -1;
  vtkAlgorithm* Watched = nullptr;
  unsigned long Observer = 0;
};
}
}

#endif
