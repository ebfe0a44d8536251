// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgTopologyView.h
 * @brief What the contour-topology workflow draws: a slice with its contours, or a candidate's
 *        mesh, and a strip of candidate thumbnails along the bottom of the view.
 *
 * One main renderer with a camera per mode (the slice seen down z, parallel; the mesh from the
 * front, a little from the right and above), a strip renderer under the thumbnails, and one
 * renderer per thumbnail. attach()/detach() put them into and out of the render window.
 */
#ifndef pvgTopologyView_h
#define pvgTopologyView_h

#include "pvgContourStack.h"
#include "pvgTopologyState.h"

#include <QString>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <vector>

class vtkActor;
class vtkCamera;
class vtkImageActor;
class vtkImageData;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;
class vtkTextActor;

namespace pvg
{
class TopologyView
{
public:
  enum class Mode
  {
    Slice,
    Mesh
  };

  TopologyView();
  ~TopologyView();
  TopologyView(const TopologyView&) = delete;
  TopologyView& operator=(const TopologyView&) = delete;

  vtkRenderer* main() const { return this->Main; }
  Mode mode() const { return this->Shown; }

  /// Puts the view's renderers into `window` (in place of the scene's) / takes them out.
  void attach(vtkRenderWindow* window);
  void detach(vtkRenderWindow* window);

  /// One thumbnail per candidate (its preview), in a strip of at least four slots; `window`
  /// (may be null) is the render window the view is attached to.
  void setCandidates(const std::vector<ListedCandidate>& candidates, vtkRenderWindow* window);
  /// Highlights thumbnail `index` (-1: none).
  void markPicked(int index);
  /// The thumbnail under window pixel (x, y), or -1.
  int thumbnailAt(int x, int y) const;

  /// Shows the slice mode or the mesh mode (the mesh only when one was set).
  void setMode(Mode mode, bool volume);
  /// The mesh of the candidate picked, with the stack's contours as lines; `resetCamera` places
  /// the mesh camera to fit it.
  void setMesh(vtkPolyData* mesh, const ContourStack& stack, const QString& caption,
               bool resetCamera);
  /// The slice `k` (index above the extent's start) of `volume` (may be null) at z, with the
  /// contours of the stack's slice `at` drawn bright and the others faint, flat on it.
  void showSlice(vtkImageData* volume, int k, double z, const ContourStack& stack, int at,
                 const QString& caption);
  /// The next showSlice places the slice camera afresh (a new volume).
  void forgetSliceCamera() { this->SliceCameraSet = false; }

private:
  void resetSliceCamera(vtkImageData* volume, double z);

  Mode Shown = Mode::Slice;
  bool HasMesh = false;
  bool SliceCameraSet = false;
  vtkNew<vtkRenderer> Main;
  vtkNew<vtkCamera> SliceCamera;
  vtkNew<vtkCamera> MeshCamera;
  vtkNew<vtkImageActor> SliceImage;
  vtkSmartPointer<vtkActor> SliceContours;
  vtkSmartPointer<vtkActor> OtherContours;
  vtkNew<vtkActor> MeshActor;
  vtkSmartPointer<vtkActor> MeshContours;
  vtkNew<vtkTextActor> Caption;
  std::vector<vtkSmartPointer<vtkRenderer>> Thumbs;
  vtkNew<vtkRenderer> Strip; // the strip's background, under the thumbnails and empty slots
};
}

#endif
