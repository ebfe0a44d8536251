// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgVolumeFrameCache.h
 * @brief The studio's volume rendering on llvmpipe: quick while things change, full when idle,
 * and never cast twice for the same view.
 *
 * A full-quality ray cast of the default head at the studio's window size takes seconds on
 * Mesa llvmpipe with two cores (issue 10; Documentation/benchmarks.md). pvg::VolumeFrameCache
 * makes the view answer at once:
 *  - Level of detail. Every render the view makes runs at interactive quality
 *    (vtkPVGVolumeScene::SetInteractive: a ray every 3 pixels, sampled at the voxel spacing; the
 *    render window's DesiredUpdateRate is VTK's interactive rate, InteractiveRate). Once the
 *    view has been idle for IdleMilliseconds (no new render asked for, no mouse button held),
 *    one render runs at full quality (a ray per pixel, a third of the voxel spacing apart) at
 *    VTK's still rate.
 *  - Frame reuse. After a full-quality render the volume's layer (the scene renderer, drawn
 *    before the workflows' overlay layer) is read back. While the camera, the view's size, the
 *    volume's data, mapper and transfer function stay the same, later renders show that image
 *    as the renderer's background instead of casting rays again: a caught region, a stroke or
 *    a panel change costs the drawing of its own props only. Frames are reused only when the
 *    scene renderer holds nothing but the volume and 2D props (strokes), which an image
 *    underneath cannot hide wrongly; any 3D prop beside the volume renders everything anew.
 */
#ifndef pvgVolumeFrameCache_h
#define pvgVolumeFrameCache_h

#include <QObject>

#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkWeakPointer.h>

#include <array>
#include <functional>
#include <vector>

class QTimer;
class vtkImageData;
class vtkObject;
class vtkProp;
class vtkTexture;
class vtkVolume;

namespace pvg
{
class QVTKOpenGLWidget;

class VolumeFrameCache : public QObject
{
  Q_OBJECT // findChild<VolumeFrameCache*> must not match any QObject

public:
  /// `volume` returns the volume prop shown (nullptr when none); `quality(true)` switches the
  /// volume rendering to its interactive quality (vtkPVGVolumeScene::SetInteractive), false
  /// back to full quality.
  VolumeFrameCache(QVTKOpenGLWidget* view, vtkRenderer* renderer,
                   std::function<vtkVolume*()> volume, std::function<void(bool)> quality);
  ~VolumeFrameCache() override;

  /// Frames per second asked for while the view changes. 15 (VTK's interactor default).
  static constexpr double InteractiveRate = 15.0;
  /// Idle time before the full-quality render, in milliseconds.
  static constexpr int IdleMilliseconds = 400;

  /// Renders now at full quality, never from the kept image; returns the milliseconds it took
  /// (to the end of the GPU's work): the reference of --measure-responsiveness.
  double renderFull();

  /// Every frame at full quality, cast anew (for pictures: --screenshot). Default off.
  void setAlwaysFull(bool full) { this->AlwaysFull = full; }

  /// Whether the last render of the scene reused the cached frame.
  bool lastRenderReused() const { return this->Reused; }
  /// Whether the last render cast the volume at full quality.
  bool lastRenderFull() const { return this->Full; }

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  using Key = std::array<double, 17>;
  Key currentKey(vtkVolume* volume) const;
  void onStart(vtkObject*, unsigned long, void*);
  void onEnd(vtkObject*, unsigned long, void*);
  void onWindowStart(vtkObject*, unsigned long, void*);
  bool onlyOverlaysBeside(vtkVolume* volume) const;
  void refine();

  QVTKOpenGLWidget* View;
  // Weak: the view and the scene own them and must release them while the GL context lives
  // (the cache, a child of the view, may outlive both).
  vtkWeakPointer<vtkRenderer> Renderer;
  vtkWeakPointer<vtkRenderWindow> Window;
  std::function<vtkVolume*()> Volume;
  std::function<void(bool)> Quality;
  bool ButtonsDown = false;
  bool AlwaysFull = false;
  vtkNew<vtkImageData> Frame;
  vtkNew<vtkTexture> Texture;
  Key FrameKey{};
  bool HaveFrame = false;
  bool Reused = false;
  bool Full = false;
  bool Refining = false; // the render now is the idle full-quality one
  bool HidVolume = false;
  bool ShowOverlaysNext = false;      // the refined frame was taken without the 2D props
  std::vector<vtkProp*> HiddenProps; // hidden during the full-quality render
  QTimer* Idle = nullptr;
  unsigned long Observers[3] = { 0, 0, 0 };
};
}

#endif
