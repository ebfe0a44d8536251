// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgVolumeFrameCache.h"

#include "pvgQVTKOpenGLWidget.h"

#include <QApplication>
#include <QMouseEvent>

#include <cstdint>

#include <chrono>
#include <QTimer>

#include <vtkAbstractVolumeMapper.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkDataSet.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkMatrix4x4.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

namespace pvg
{
namespace
{
// vtkRenderWindowInteractor's still rate: the mapper casts at full quality.
constexpr double StillRate = 0.0001;
}

VolumeFrameCache::VolumeFrameCache(QVTKOpenGLWidget* view, vtkRenderer* renderer,
                                   std::function<vtkVolume*()> volume,
                                   std::function<void(bool)> quality)
  : QObject(view)
  , View(view)
  , Renderer(renderer)
  , Volume(std::move(volume))
  , Quality(std::move(quality))
  , Window(view->renderWindow())
{
  view->installEventFilter(this); // a drag under way holds the full-quality render back
  this->Texture->InterpolateOff();
  this->Texture->SetInputData(this->Frame);
  this->Idle = new QTimer(this);
  this->Idle->setSingleShot(true);
  this->Idle->setInterval(IdleMilliseconds);
  QObject::connect(this->Idle, &QTimer::timeout, this, [this]() { this->refine(); });
  this->Observers[0] =
    renderer->AddObserver(vtkCommand::StartEvent, this, &VolumeFrameCache::onStart);
  this->Observers[1] = renderer->AddObserver(vtkCommand::EndEvent, this, &VolumeFrameCache::onEnd);
  this->Observers[2] = view->renderWindow()->AddObserver(vtkCommand::StartEvent, this,
                                                         &VolumeFrameCache::onWindowStart);
  // The interactor's camera motions end with a render at its still rate: make that one quick
  // as well; the full-quality render follows when the view is idle.
  view->interactor()->SetStillUpdateRate(InteractiveRate);
  view->interactor()->SetDesiredUpdateRate(InteractiveRate);
}

VolumeFrameCache::~VolumeFrameCache()
{
  // The view may be gone already (the cache is its child): its render window is held here.
  if (this->Renderer)
  {
    this->Renderer->RemoveObserver(this->Observers[0]);
    this->Renderer->RemoveObserver(this->Observers[1]);
  }
  if (this->Window)
  {
    this->Window->RemoveObserver(this->Observers[2]);
  }
}

VolumeFrameCache::Key VolumeFrameCache::currentKey(vtkVolume* volume) const
{
  Key key{};
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  double v[3];
  camera->GetPosition(v);
  std::copy(v, v + 3, key.begin());
  camera->GetFocalPoint(v);
  std::copy(v, v + 3, key.begin() + 3);
  camera->GetViewUp(v);
  std::copy(v, v + 3, key.begin() + 6);
  key[9] = camera->GetViewAngle();
  key[10] = camera->GetParallelProjection() ? camera->GetParallelScale() : -1.0;
  const int* size = this->Renderer->GetSize();
  key[11] = size[0];
  key[12] = size[1];
  // Data, mapper and transfer function (the property's MTime covers its functions).
  vtkAbstractVolumeMapper* mapper = volume->GetMapper();
  key[13] = static_cast<double>(reinterpret_cast<std::uintptr_t>(mapper ? mapper->GetDataSetInput() : nullptr) % 1000000007);
  key[14] = static_cast<double>(volume->GetProperty()->GetMTime());
  key[15] = static_cast<double>(mapper && mapper->GetDataSetInput() ? mapper->GetDataSetInput()->GetMTime() : 0);
  key[16] = static_cast<double>(volume->GetUserMatrix() ? volume->GetUserMatrix()->GetMTime() : 0);
  return key;
}

bool VolumeFrameCache::onlyOverlaysBeside(vtkVolume* volume) const
{
  vtkPropCollection* props = this->Renderer->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    if (prop == volume || !prop->GetVisibility())
    {
      continue;
    }
    // 2D props (the stroke, text) lie above the image anyway; anything 3D must be rendered
    // with the volume's depth.
    if (!prop->IsA("vtkActor2D") && !prop->IsA("vtkPVGStrokeRepresentation"))
    {
      return false;
    }
  }
  return true;
}

void VolumeFrameCache::onWindowStart(vtkObject*, unsigned long, void*)
{
  const bool full = this->Refining || this->AlwaysFull;
  this->View->renderWindow()->SetDesiredUpdateRate(full ? StillRate : InteractiveRate);
  if (this->Quality)
  {
    this->Quality(!full);
  }
}

bool VolumeFrameCache::eventFilter(QObject* watched, QEvent* event)
{
  if (event->type() == QEvent::MouseButtonPress)
  {
    this->ButtonsDown = true;
  }
  else if (event->type() == QEvent::MouseButtonRelease)
  {
    this->ButtonsDown = static_cast<QMouseEvent*>(event)->buttons() != Qt::NoButton;
  }
  return QObject::eventFilter(watched, event);
}

void VolumeFrameCache::onStart(vtkObject*, unsigned long, void*)
{
  this->Reused = false;
  this->Full = false;
  vtkVolume* volume = this->Volume ? this->Volume() : nullptr;
  if (this->HidVolume && volume)
  {
    volume->VisibilityOn();
  }
  this->HidVolume = false;
  this->Renderer->TexturedBackgroundOff();
  if (!volume || !this->Renderer->HasViewProp(volume))
  {
    return;
  }
  const bool overlaysOnly = this->onlyOverlaysBeside(volume);
  if (this->AlwaysFull)
  {
    return; // every frame cast at full quality (pictures), nothing kept
  }
  if (!this->Refining && this->HaveFrame && overlaysOnly && this->currentKey(volume) == this->FrameKey)
  {
    // The same view of the same volume: its image underneath, no rays cast.
    volume->VisibilityOff();
    this->HidVolume = true;
    this->Renderer->SetBackgroundTexture(this->Texture);
    this->Renderer->TexturedBackgroundOn();
    this->Reused = true;
    return;
  }
  this->Full = this->Refining;
  if (!this->Refining)
  {
    this->Idle->start(); // full quality once nothing asks for another frame for a while
  }
  else if (overlaysOnly)
  {
    // The full-quality frame is kept without the 2D props (a stroke shown now must not stay in
    // the image); refine() renders them over it right after, from the kept image.
    vtkPropCollection* props = this->Renderer->GetViewProps();
    vtkCollectionSimpleIterator it;
    props->InitTraversal(it);
    while (vtkProp* prop = props->GetNextProp(it))
    {
      if (prop != volume && prop->GetVisibility())
      {
        prop->VisibilityOff();
        this->HiddenProps.push_back(prop);
      }
    }
  }
}

void VolumeFrameCache::onEnd(vtkObject*, unsigned long, void*)
{
  vtkVolume* volume = this->Volume ? this->Volume() : nullptr;
  if (this->HidVolume && volume)
  {
    volume->VisibilityOn(); // hidden for this render only (bounds, clipping ranges need it)
  }
  this->HidVolume = false;
  const bool clean = this->Full && volume && this->onlyOverlaysBeside(volume);
  for (vtkProp* prop : this->HiddenProps)
  {
    prop->VisibilityOn();
  }
  const bool hadOverlays = !this->HiddenProps.empty();
  this->HiddenProps.clear();
  if (!clean)
  {
    return;
  }
  this->ShowOverlaysNext = hadOverlays;
  // The volume's layer is complete, with nothing but the volume in it: keep it.
  const int* origin = this->Renderer->GetOrigin();
  const int* size = this->Renderer->GetSize();
  vtkNew<vtkUnsignedCharArray> pixels;
  if (!this->View->renderWindow()->GetPixelData(origin[0], origin[1], origin[0] + size[0] - 1,
                                               origin[1] + size[1] - 1, 0, pixels, 0))
  {
    return;
  }
  this->Frame->SetDimensions(size[0], size[1], 1);
  pixels->SetName("frame");
  this->Frame->GetPointData()->SetScalars(pixels);
  this->Frame->Modified();
  this->FrameKey = this->currentKey(volume);
  this->HaveFrame = true;
}

double VolumeFrameCache::renderFull()
{
  const auto start = std::chrono::steady_clock::now();
  this->Refining = true;
  this->View->renderWindow()->Render();
  this->View->renderWindow()->WaitForCompletion();
  this->Refining = false;
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void VolumeFrameCache::refine()
{
  vtkVolume* volume = this->Volume ? this->Volume() : nullptr;
  if (!volume || !this->Renderer->HasViewProp(volume) || !this->View->isVisible())
  {
    return;
  }
  if (this->ButtonsDown || QApplication::mouseButtons() != Qt::NoButton)
  {
    this->Idle->start(); // a drag is under way: later
    return;
  }
  this->Refining = true;
  this->ShowOverlaysNext = false;
  this->View->renderWindow()->Render(); // synchronous: the frame is shown by the next paintGL
  this->Refining = false;
  if (this->ShowOverlaysNext)
  {
    this->View->render(); // the 2D props over the kept image: no rays cast
  }
}
}
