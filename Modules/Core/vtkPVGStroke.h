// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVGStroke
 * @brief   a freeform 2D stroke with the camera and window it was drawn over
 *
 * vtkPVGStroke holds a polyline in VTK display coordinates (pixels, origin bottom-left) and
 * the camera (with window size) of the view it was drawn on, so that it can be swept into the
 * data anywhere (see vtkPVGStrokeSweep). It reads and writes PVG's stroke JSON and answers the
 * 2D questions the workflows ask: closed or open (ends within 20 pixels, Owada's dissertation,
 * section 6.2), clockwise or not, self-intersecting or not.
 *
 * @sa vtkPVGStrokeSweep
 */
#ifndef vtkPVGStroke_h
#define vtkPVGStroke_h

#include "PVGCoreModule.h"
#include "vtkObject.h"

#ifndef __VTK_WRAP__
#include "pvgStrokeGeometry.h"
#endif

#include <string>

class vtkCamera;

class PVGCORE_EXPORT vtkPVGStroke : public vtkObject
{
public:
  static vtkPVGStroke* New();
  vtkTypeMacro(vtkPVGStroke, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Reads a stroke JSON file. Returns false and sets ErrorMessage on a malformed file; the
  /// stroke is then unchanged.
  bool Load(const char* fileName);
  /// Writes the stroke as JSON (atomically). Returns false and sets ErrorMessage on failure.
  bool Save(const char* fileName);
  /// Same as Load/Save on JSON text.
  bool SetFromJSON(const char* text);
  std::string GetAsJSON();
  /// The last error, one line naming the field ("" after a success).
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }

  /// Removes all points (the camera stays).
  void Initialize();
  void AddPoint(double x, double y);
  int GetNumberOfPoints();
  void GetPoint(int i, double point[2]);

  /// Copies the camera and the size of the window the stroke was drawn in.
  void SetCamera(vtkCamera* camera, int windowWidth, int windowHeight);
  /// Sets `camera` to the stroke's camera (position, focus, up, angle, projection, clipping).
  void GetCamera(vtkCamera* camera);
  void GetWindowSize(int size[2]);

  ///@{
  /// Closed mode: -1 decides from the ends (default), 0 forces open, 1 forces closed.
  void SetClosedMode(int mode);
  int GetClosedMode();
  ///@}
  /// Whether the stroke is treated as closed.
  bool IsClosed();
  /// Whether a closed reading of the stroke runs clockwise on screen.
  bool IsClockwise();
  bool SelfIntersects();
  /// Replaces the points by points `spacing` pixels apart along the stroke.
  void Resample(double spacing);
  double GetLength();

#ifndef __VTK_WRAP__
  const pvg::Stroke& GetStroke() const
  {
    return this->Data;
  }
  void SetStroke(const pvg::Stroke& stroke);
#endif

protected:
  vtkPVGStroke();
  ~vtkPVGStroke() override;

private:
  vtkPVGStroke(const vtkPVGStroke&) = delete;
  void operator=(const vtkPVGStroke&) = delete;

  pvg::Stroke Data;
  std::string ErrorMessage;
};

#endif
