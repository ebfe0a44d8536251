// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStrokeInput.h
 * @brief Every mouse move counts while a stroke is drawn.
 *
 * Qt folds mouse moves that come faster than the application handles them into one (on X11);
 * while the view renders (slow on llvmpipe), a stroke would lose its shape. A
 * pvg::StrokeCompression observes a stroke style's Start/EndInteractionEvent and turns Qt's
 * Qt::AA_CompressHighFrequencyEvents off while the style draws, restoring it afterwards.
 */
#ifndef pvgStrokeInput_h
#define pvgStrokeInput_h

#include <vtkNew.h>

class vtkCallbackCommand;
class vtkObject;
class vtkPVGInteractorStyleStroke;

namespace pvg
{
class StrokeCompression
{
public:
  explicit StrokeCompression(vtkPVGInteractorStyleStroke* style);
  ~StrokeCompression();
  StrokeCompression(const StrokeCompression&) = delete;
  StrokeCompression& operator=(const StrokeCompression&) = delete;

private:
  static void OnInteraction(vtkObject*, unsigned long event, void* clientData, void*);

  vtkPVGInteractorStyleStroke* Style;
  vtkNew<vtkCallbackCommand> Observer;
  bool CompressionWas = true;
  bool CompressionOff = false;
};
}

#endif
