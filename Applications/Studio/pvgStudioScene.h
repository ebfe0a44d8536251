// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStudioScene.h
 * @brief The data the studio shows: one volume (volume rendered) or one mesh, with its camera.
 *
 * Opening a file replaces what is shown only once the file has been read completely: a bad
 * file throws pvg::InputError and leaves the scene as it was.
 */
#ifndef pvgStudioScene_h
#define pvgStudioScene_h

#include <vtkSmartPointer.h>

#include <array>
#include <string>

class vtkActor;
class vtkImageData;
class vtkPVGTransferFunctionPreset;
class vtkPVGVolumeScene;
class vtkPolyData;
class vtkRenderer;
class vtkVolume;

namespace pvg
{
class StudioScene
{
public:
  StudioScene();
  ~StudioScene();
  StudioScene(const StudioScene&) = delete;
  StudioScene& operator=(const StudioScene&) = delete;

  enum class Kind
  {
    None,
    Volume,
    Mesh
  };

  /// What the status bar shows about the data.
  struct Info
  {
    std::string Path;
    Kind What = Kind::None;
    std::array<int, 3> Dimensions{ 0, 0, 0 };       ///< volumes
    std::array<double, 3> Spacing{ 0.0, 0.0, 0.0 }; ///< volumes
    std::array<double, 2> ScalarRange{ 0.0, 0.0 };  ///< volumes: first component
    int Components = 0;                             ///< volumes
    long long Points = 0;                           ///< meshes
    long long Cells = 0;                            ///< meshes
  };

  /// The renderer holding the scene's props (dark background, one light kit).
  vtkRenderer* renderer() const;

  /// Reads a volume or a mesh (by extension: meshes are .vtp .stl .obj .ply .off) and shows it.
  /// Throws pvg::InputError (one line naming the file) and keeps the current data on failure.
  void open(const std::string& path);

  /// Sets the transfer function by shipped name or preset file path, for the current volume
  /// and the volumes opened later. Throws pvg::InputError if it cannot be read.
  void setPreset(const std::string& nameOrPath);
  /// The name of the preset in use ("" before a volume has chosen one).
  std::string presetName() const;
  /// The preset object of the volume shown (nullptr when no volume is shown): what the
  /// person sees, handed to the volume catcher.
  vtkPVGTransferFunctionPreset* preset() const;

  /// Places the camera at an anatomical view ("left", ...) for a view of width x height device
  /// pixels, and remembers it for resetView(). Throws pvg::InputError for an unknown name.
  void setView(const std::string& view, int width, int height);
  /// The last anatomical view asked for ("left" by default).
  const std::string& viewName() const { return this->View; }
  /// Returns to the last anatomical view.
  void resetView(int width, int height);

  const Info& info() const { return this->Current; }
  /// How long the last open() took to read the file and to set up its rendering (ms).
  double lastReadMilliseconds() const { return this->ReadMs; }
  double lastSetupMilliseconds() const { return this->SetupMs; }
  vtkImageData* volume() const;
  /// Interactive (quick) or full quality of the volume rendering (vtkPVGVolumeScene).
  void setInteractive(bool interactive);
  /// The volume prop in the renderer (nullptr when no volume is shown).
  vtkVolume* volumeProp() const;
  vtkPolyData* mesh() const;

private:
  void showVolume(vtkImageData* image);
  void showMesh(vtkPolyData* mesh);

  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkPVGVolumeScene> VolumeScene;
  vtkSmartPointer<vtkActor> MeshActor;
  vtkSmartPointer<vtkImageData> Volume;
  vtkSmartPointer<vtkPolyData> Mesh;
  Info Current;
  std::string View = "left";
  double ReadMs = 0.0;
  double SetupMs = 0.0;
};

/// A one-line summary of the data for the status bar and the window title.
std::string DescribeDimensions(const StudioScene::Info& info);
}

#endif
