// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStrokeInput.h
 * @brief Every mouse move counts while a stroke is drawn, and is shown at once.
 *
 * Qt folds mouse moves that come faster than the application handles them into one (on X11);
 * while the view renders (slow on llvmpipe), a stroke would lose its shape. A
 * pvg::StrokeCompression observes a stroke style's Start/EndInteractionEvent and turns Qt's
 * Qt::AA_CompressHighFrequencyEvents off while the style draws, restoring it afterwards.
 *
 * Where the view has a pvg::StrokeOverlay (the studio's window makes one), it also draws the
 * stroke there: at the press it turns the style's rendering off for that stroke
 * (vtkPVGInteractorStyleStroke::RenderWhileDrawingOff), so no volume is rendered between press
 * and release, and each InteractionEvent (a new point) repaints the overlay only.
 */
#ifndef pvgStrokeInput_h
#define pvgStrokeInput_h

#include <QPointer>

#include <vtkNew.h>

class vtkCallbackCommand;
class vtkObject;
class vtkPVGInteractorStyleStroke;

namespace pvg
{
class StrokeOverlay;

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
  QPointer<StrokeOverlay> Overlay; // the view's overlay while a stroke is drawn there
};
}

#endif
