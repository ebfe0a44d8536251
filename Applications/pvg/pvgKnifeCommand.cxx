// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg knife: cut, peel and deform a closed mesh by a freeform stroke or by replayed knife
// gestures (PVG::Knife).
#include "pvgCommand.h"
#include "pvgCommandLine.h"
#include "pvgOffscreenPicture.h"

#include "pvgAtomicFile.h"
#include "pvgError.h"
#include "pvgJsonFormats.h"
#include "pvgIllustrationModel.h"
#include "pvgIllustrationSection.h"
#include "pvgKnifeCapTexture.h"
#include "pvgKnifeIllustration.h"
#include "pvgKnifePieces.h"
#include "pvgKnifeScript.h"
#include "pvgKnifeSession.h"
#include "pvgKnifeTarget.h"
#include "pvgMeshCut.h"
#include "pvgKnifeVolumeColours.h"
#include "pvgMeshIO.h"
#include "pvgPatientSpace.h"
#include "pvgVolumeIO.h"
#include "pvgPolyDataMesh.h"
#include "pvgSolidMesh.h"
#include "pvgSolidOverlap.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPVGCloseHoles.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkPointData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>

namespace
{
const char* Usage =
  "usage: pvg knife MODEL (--stroke STROKE.json | --script KNIFE.json) [--out OUT.vtp|.ply|.stl]\n"
  "                 [--discarded OUT] [--png OUT.png [--camera CAMERA.json]] [--report R.json]\n"
  "                 [--target NAME|TARGET.ply] [--volume VOLUME [--preset PRESET]]\n"
  "                 [--close-holes]\n"
  "\n"
  "Cuts a closed triangle mesh the way the dissertation's knife does (chapter 7). --stroke: the\n"
  "stroke swept along its view splits the model and the part on its left is thrown away.\n"
  "--script: the knife's gestures (put by a click or press-wait-drag, right drag turns the view,\n"
  "left drag moves the blade in normal or skin-peel mode, a pause snicks and later motion\n"
  "deforms, release finishes the cut; Documentation/knife.md) are replayed; skin peel throws the\n"
  "peeled layer away, normal mode the smaller side, a deformation nothing. --out gets the kept\n"
  "pieces (cell array Cap: 1 on cut faces), --discarded the others (not written when there are\n"
  "none), --png a picture (kept pieces with orange caps, the thrown-away part translucent and\n"
  "lifted off; seen from the view after the gestures, or from the direction of --camera, fitted\n"
  "to the pieces), --report the mode, r, path length, volumes, pieces and timings. --target (a\n"
  "preset of the model's own box: half (x >= its centre), quarter (x, y >= the centre), wedge\n"
  "(60 degrees about its z axis towards +x), slab (the middle third along x); or a closed mesh):\n"
  "the cutting game's score, the intersection over union of the kept pieces' volume with the\n"
  "target's (exact), printed and in the report as 'score'. --volume (the volume\n"
  "MODEL was made from, e.g. by `pvg catch`; a mesh tagged LPS or RAS is placed by the volume's\n"
  "header): the caps are coloured by the volume sampled trilinearly through --preset (a preset\n"
  "file or shipped name; default as `pvg render` chooses), written as point and cell scalars\n"
  "'Colour' (RGB) in --out and --discarded and drawn by --png. MODEL may be a volumetric\n"
  "illustration model (.json, Documentation/volumetric-illustration.md): its outer surface is\n"
  "cut and every cap textured by the illustration section of its cut. --close-holes fills the\n"
  "holes of an open mesh first (vtkPVGCloseHoles: a surface caught where its region meets the\n"
  "volume's border, a scan).\n";

double Since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}

/// Pieces (kept or not) as one polydata with the Cap and PieceId cell arrays.
vtkSmartPointer<vtkPolyData> Pieces(const pvg::KnifeOutcome& outcome, bool kept)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  pvg::KnifePiecesToPolyData(outcome, kept, data);
  return data;
}

void AddPieces(vtkRenderer* renderer, vtkPolyData* data, double opacity, const double offset[3],
               const pvg::Colour3& surface)
{
  if (data->GetNumberOfCells() == 0)
  {
    return;
  }
  // Caps and surface in two colours: one actor each, picked by the Cap array.
  for (int cap = 0; cap <= 1; ++cap)
  {
    vtkNew<vtkPolyData> part;
    vtkNew<vtkCellArray> polys;
    vtkDataArray* labels = data->GetCellData()->GetArray(pvg::arrays::Cap);
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    data->GetPolys()->InitTraversal();
    for (vtkIdType c = 0; data->GetPolys()->GetNextCell(n, ids); ++c)
    {
      if ((labels && labels->GetTuple1(c) > 0.5) == (cap == 1))
      {
        polys->InsertNextCell(n, ids);
      }
    }
    if (polys->GetNumberOfCells() == 0)
    {
      continue;
    }
    part->SetPoints(data->GetPoints());
    part->SetPolys(polys);
    vtkDataArray* colours = cap ? data->GetPointData()->GetArray(pvg::arrays::Colour) : nullptr;
    if (colours)
    {
      part->GetPointData()->SetScalars(colours); // textured caps
    }
    vtkNew<vtkPolyDataNormals> partNormals;
    partNormals->SetInputData(part);
    partNormals->SetFeatureAngle(cap ? 89.0 : 40.0);
    vtkNew<vtkPolyDataMapper> partMapper;
    partMapper->SetInputConnection(partNormals->GetOutputPort());
    partMapper->SetScalarVisibility(colours != nullptr);
    if (colours)
    {
      partMapper->SetScalarModeToUsePointData();
      partMapper->SetColorModeToDirectScalars();
    }
    vtkNew<vtkActor> actor;
    actor->SetMapper(partMapper);
    if (cap)
    {
      actor->GetProperty()->SetColor(0.96, 0.55, 0.2);
    }
    else
    {
      actor->GetProperty()->SetColor(surface[0], surface[1], surface[2]);
    }
    actor->GetProperty()->SetOpacity(opacity);
    actor->GetProperty()->SetSpecular(colours ? 0.0 : 0.3);
    actor->SetPosition(offset[0], offset[1], offset[2]);
    renderer->AddActor(actor);
  }
}

void WriteKnifePicture(vtkPolyData* kept, vtkPolyData* discarded, const pvg::Camera& camera,
                       const pvg::Colour3& surface, const std::string& path)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  const double none[3] = { 0, 0, 0 };
  AddPieces(renderer, kept, 1.0, none, surface);
  // The thrown-away part lifted off the kept one, away from its centre, by a fifth of the size.
  double offset[3] = { 0, 0, 0 };
  if (discarded->GetNumberOfPoints() > 0)
  {
    double bk[6], bd[6];
    kept->GetBounds(bk);
    discarded->GetBounds(bd);
    double away[3], size = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      away[k] = 0.5 * (bd[2 * k] + bd[2 * k + 1]) - 0.5 * (bk[2 * k] + bk[2 * k + 1]);
      size = std::max(size, bk[2 * k + 1] - bk[2 * k]);
    }
    const double length = std::sqrt(away[0] * away[0] + away[1] * away[1] + away[2] * away[2]);
    for (int k = 0; k < 3; ++k)
    {
      offset[k] = length > 0 ? 0.2 * size * away[k] / length : 0.0;
    }
  }
  AddPieces(renderer, discarded, 0.35, offset, surface);
  pvg::ApplyCamera(camera, renderer->GetActiveCamera());
  renderer->ResetCamera();
  pvg::cli::WritePicture(renderer, camera.WindowSize[0], camera.WindowSize[1], path);
}

int Knife(const pvg::cli::Arguments& args)
{
  const pvg::cli::ParsedArguments parsed(
    args, { "stroke", "script", "out", "discarded", "png", "report", "camera", "target", "volume",
            "preset" },
    { "close-holes" });
  parsed.ExpectPositionals(1, 1, "MODEL (see 'pvg knife --help')");
  const auto strokePath = parsed.Value("stroke");
  const auto scriptPath = parsed.Value("script");
  if (strokePath.has_value() == scriptPath.has_value())
  {
    throw pvg::InputError("give either --stroke STROKE.json or --script KNIFE.json");
  }
  // Outputs checked before any work: kinds, folders, and never an input.
  parsed.CheckOutputs({ { "out", pvg::cli::OutputKind::Mesh },
                        { "discarded", pvg::cli::OutputKind::Mesh },
                        { "png", pvg::cli::OutputKind::Png },
                        { "report", pvg::cli::OutputKind::Json } });
  const auto pngPath = parsed.Value("png");
  if (pngPath)
  {
    pvg::cli::RequireDisplay(); // before the work, not after it
  }
  if (parsed.Value("preset") && !parsed.Value("volume"))
  {
    throw pvg::InputError("--preset colours the caps by a volume: give --volume VOLUME too");
  }
  std::optional<pvg::Camera> pictureCamera;
  if (const auto cameraPath = parsed.Value("camera"))
  {
    pictureCamera = pvg::ReadCameraFile(*cameraPath);
  }
  const std::string modelPath = parsed.Positionals()[0];
  const auto totalStart = std::chrono::steady_clock::now();

  // Inputs first, all checked: the script or stroke, then the model.
  std::optional<pvg::KnifeScript> script;
  std::optional<pvg::Stroke> stroke;
  if (scriptPath)
  {
    script = pvg::ReadKnifeScript(*scriptPath);
  }
  else
  {
    stroke = pvg::ReadStrokeFile(*strokePath);
  }
  const auto loadStart = std::chrono::steady_clock::now();
  // MODEL: a closed mesh, or an illustration model whose outer surface is cut.
  const bool illustration = modelPath.size() > 5 &&
    (modelPath.compare(modelPath.size() - 5, 5, ".json") == 0 ||
     modelPath.compare(modelPath.size() - 5, 5, ".JSON") == 0);
  std::optional<pvg::IllustrationModel> illustrationModel;
  vtkSmartPointer<vtkPolyData> data;
  std::optional<pvg::SolidMesh> solid;
  int holesClosed = 0;
  if (illustration)
  {
    if (parsed.Value("volume"))
    {
      throw pvg::InputError("--volume colours the caps of a mesh; an illustration model's caps "
                            "are textured by its regions");
    }
    illustrationModel = pvg::ReadIllustrationModel(modelPath);
    solid = pvg::SolidMesh::FromIndexedMesh(pvg::IllustrationOuterSurface(*illustrationModel),
                                            modelPath);
  }
  else
  {
    data = pvg::ReadMesh(modelPath);
    if (parsed.Has("close-holes"))
    {
      // A surface open where it met its volume's border (a caught organ), or a scan.
      vtkNew<vtkPVGCloseHoles> close;
      close->SetInputData(data);
      close->Update();
      if (close->GetErrorMessage()[0] != '\0')
      {
        throw pvg::InputError(modelPath + ": " + close->GetErrorMessage());
      }
      holesClosed = close->GetNumberOfHolesClosed();
      vtkSmartPointer<vtkPolyData> closed = vtkSmartPointer<vtkPolyData>::New();
      closed->DeepCopy(close->GetOutput());
      closed->GetFieldData()->ShallowCopy(data->GetFieldData()); // the SPACE tag
      data = closed;
    }
    solid =
      pvg::SolidMesh::FromIndexedMesh(pvg::IndexedMeshFromPolyData(data, modelPath), modelPath);
  }
  const pvg::SolidMesh& model = *solid;
  // The game's target: a preset of the model's own box (half, quarter, wedge, slab) or a mesh.
  std::optional<pvg::SolidMesh> target;
  std::optional<pvg::KnifeTarget> targetPreset;
  if (const auto targetName = parsed.Value("target"))
  {
    if (pvg::IsKnifeTargetPreset(*targetName))
    {
      targetPreset = pvg::KnifeTargetPreset(*targetName, model.Bounds());
    }
    else if (targetName->find('.') == std::string::npos)
    {
      pvg::KnifeTargetPreset(*targetName, model.Bounds()); // throws, listing the presets
    }
    else
    {
      target = pvg::SolidMesh::FromIndexedMesh(
        pvg::IndexedMeshFromPolyData(pvg::ReadMesh(*targetName), *targetName), *targetName);
    }
  }
  // The volume MODEL was made from: its colour map and the model's place in its data frame.
  vtkSmartPointer<vtkImageData> volumeImage;
  std::optional<pvg::ScalarVolume> volume;
  std::unique_ptr<pvg::VolumeColourMap> colourMap;
  std::array<double, 16> toData = pvg::IdentityMatrix4();
  std::string modelSpace = "data";
  if (const auto volumePath = parsed.Value("volume"))
  {
    volumeImage = pvg::ReadVolume(*volumePath);
    volume = pvg::ScalarVolumeFromImage(volumeImage, *volumePath);
    colourMap = std::make_unique<pvg::VolumeColourMap>(
      parsed.Value("preset").value_or(""), volume->Range,
      volumeImage->GetNumberOfScalarComponents());
    if (const std::optional<pvg::MeshSpace> space = pvg::MeshFileSpace(modelPath, data))
    {
      // A mesh in the volume's patient frame (as `pvg catch` writes it): back to data.
      const std::array<double, 16> m = pvg::DataToSpaceMatrix(volumeImage, *space);
      vtkNew<vtkMatrix4x4> matrix;
      matrix->DeepCopy(m.data());
      matrix->Invert();
      for (int k = 0; k < 16; ++k)
      {
        toData[k] = matrix->GetElement(k / 4, k % 4);
      }
      modelSpace = pvg::MeshSpaceName(*space);
    }
  }
  const double loadMs = Since(loadStart);

  pvg::KnifeOutcome outcome = script ? pvg::ReplayKnifeScript(model, *script, *scriptPath)
                                           : pvg::StrokeKnifeCut(model, *stroke, *strokePath);
  const pvg::KnifeCutRecord& last = outcome.Cuts.back();

  // Textured cross-sections (section 7.2): the caps refined and coloured by the volume.
  double textureMs = 0.0;
  nlohmann::json caps;
  pvg::Colour3 surfaceColour = pvg::KnifeCapTextureOptions().SurfaceColour;
  if (illustrationModel)
  {
    // Each cap textured by the illustration section of its cut (section 7.2 after 4.4).
    const auto start = std::chrono::steady_clock::now();
    const pvg::PreparedIllustration prepared(*illustrationModel, pvg::IllustrationOptions());
    const std::vector<pvg::KnifeSection> sections =
      pvg::KnifeSections(prepared, outcome, stroke ? &*stroke : nullptr);
    pvg::KnifeCapTextureOptions options;
    options.EdgeLength = pvg::SectionEdgeLength(sections);
    options.SurfaceColour = surfaceColour = pvg::IllustrationSurfaceColour(*illustrationModel);
    const std::size_t coloured =
      pvg::TextureKnifeCaps(outcome, pvg::IllustrationCapColours(sections), options);
    // Which region each cap vertex shows (the tests check them against the model).
    nlohmann::json regions = nlohmann::json::object();
    for (const pvg::IllustrationRegion& region : illustrationModel->Regions)
    {
      regions[region.Name] = 0;
    }
    std::size_t none = 0;
    for (const pvg::KnifePiece& piece : outcome.Pieces)
    {
      std::vector<char> onCap(piece.Mesh.Points.size(), 0);
      for (std::size_t t = 0; t < piece.Mesh.Triangles.size(); ++t)
      {
        if (piece.Mesh.Patches[t] == pvg::CapPatch)
        {
          for (int v : piece.Mesh.Triangles[t])
          {
            onCap[v] = 1;
          }
        }
      }
      for (std::size_t v = 0; v < onCap.size(); ++v)
      {
        if (onCap[v])
        {
          const int r = pvg::SampleSections(sections, piece.Mesh.Points[v]).Region;
          if (r >= 0)
          {
            regions[illustrationModel->Regions[r].Name] =
              regions[illustrationModel->Regions[r].Name].get<std::size_t>() + 1;
          }
          else
          {
            ++none;
          }
        }
      }
    }
    nlohmann::json sectionList = nlohmann::json::array();
    for (const pvg::KnifeSection& section : sections)
    {
      sectionList.push_back({ { "width", section.Section.Width },
                              { "height", section.Section.Height },
                              { "pixel", section.Grid->PixelWorld() },
                              { "synthesis_ms", 1000.0 * section.Section.Seconds } });
    }
    textureMs = Since(start);
    caps = { { "source", "illustration" },
             { "sections", sectionList },
             { "edge_length", options.EdgeLength },
             { "coloured_vertices", coloured },
             { "vertex_regions", regions },
             { "vertices_without_region", none } };
  }
  if (volume)
  {
    const auto start = std::chrono::steady_clock::now();
    pvg::KnifeCapTextureOptions options;
    options.EdgeLength = volume->SmallestSpacing();
    const std::size_t coloured = pvg::TextureKnifeCaps(
      outcome, pvg::VolumeCapColours(*volume, *colourMap, toData), options);
    textureMs = Since(start);
    caps = { { "source", "volume" },
             { "volume", *parsed.Value("volume") },
             { "preset", colourMap->PresetName() },
             { "model_space", modelSpace },
             { "edge_length", options.EdgeLength },
             { "coloured_vertices", coloured } };
  }

  nlohmann::json report;
  report["model"] = modelPath;
  report[script ? "script" : "stroke"] = script ? *scriptPath : *strokePath;
  report["mode"] = last.Mode;
  report["r"] = last.R;
  report["path_length"] = last.PathLength;
  report["original_volume"] = outcome.OriginalVolume;
  if (parsed.Has("close-holes"))
  {
    report["holes_closed"] = holesClosed;
  }
  report["pieces"] = nlohmann::json::array();
  double keptVolume = 0.0, discardedVolume = 0.0;
  for (const pvg::KnifePiece& piece : outcome.Pieces)
  {
    std::size_t caps = 0;
    for (int label : piece.Mesh.Patches)
    {
      caps += label == pvg::CapPatch;
    }
    report["pieces"].push_back({ { "kept", piece.Kept },
                                 { "volume", piece.Volume },
                                 { "closed", piece.Closed },
                                 { "triangles", piece.Mesh.Triangles.size() },
                                 { "cap_triangles", caps },
                                 { "side", piece.Side },
                                 { "deformed", piece.Deformed } });
    (piece.Kept ? keptVolume : discardedVolume) += piece.Volume;
  }
  report["kept_volume"] = keptVolume;
  report["discarded_volume"] = discardedVolume;
  nlohmann::json cuts = nlohmann::json::array();
  double path = 0.0, cut = 0.0, deformation = 0.0;
  for (const pvg::KnifeCutRecord& record : outcome.Cuts)
  {
    nlohmann::json entry{ { "mode", record.Mode },
                          { "r", record.R },
                          { "path_length", record.PathLength },
                          { "finished", record.FinishedStraight ? "straight" : "arc" },
                          { "deformed", record.Deformed } };
    if (record.Mode != "stroke")
    {
      entry["knife_origin"] = record.Frame.Origin;
      entry["knife_x"] = record.Frame.X;
      entry["knife_y"] = record.Frame.Y;
    }
    if (record.Deformed)
    {
      entry["deformation_angle"] = record.DeformationAngle;
    }
    cuts.push_back(entry);
    path += record.PathMs;
    cut += record.CutMs;
    deformation += record.DeformationMs;
  }
  report["cuts"] = cuts;
  if (!caps.is_null())
  {
    report["caps"] = caps;
  }
  double scoreMs = 0.0;
  std::optional<pvg::OverlapScore> score;
  if (target || targetPreset)
  {
    // The game (section 7.2): the kept pieces against the target, exactly.
    const auto start = std::chrono::steady_clock::now();
    std::vector<pvg::SolidMesh> keptSolids;
    for (const pvg::KnifePiece& piece : outcome.Pieces)
    {
      if (piece.Kept)
      {
        keptSolids.push_back(pvg::KnifePieceSolid(piece));
      }
    }
    std::vector<const pvg::SolidMesh*> solids;
    for (const pvg::SolidMesh& solid : keptSolids)
    {
      solids.push_back(&solid);
    }
    score = targetPreset ? pvg::ScoreKnifeTarget(solids, model, *targetPreset)
                         : pvg::ScoreOverlap(solids, *target);
    scoreMs = Since(start);
    report["target"] = *parsed.Value("target");
    report["target_kind"] = targetPreset ? "preset" : "mesh";
    report["score"] = score->IntersectionOverUnion;
    report["target_volume"] = score->Target;
    report["intersection_volume"] = score->Intersection;
  }

  const vtkSmartPointer<vtkPolyData> kept = Pieces(outcome, true);
  const vtkSmartPointer<vtkPolyData> discarded = Pieces(outcome, false);
  // Everything checked and computed: only now is anything written (all or nothing).
  if (const auto out = parsed.Value("out"))
  {
    pvg::WriteMesh(*out, kept);
  }
  if (const auto out = parsed.Value("discarded"))
  {
    if (discarded->GetNumberOfCells() > 0)
    {
      pvg::WriteMesh(*out, discarded);
    }
    else
    {
      std::cout << "nothing was thrown away (a deformation keeps both parts): " << *out
                << " not written\n";
    }
  }
  double pictureMs = 0.0;
  if (pngPath)
  {
    const auto start = std::chrono::steady_clock::now();
    WriteKnifePicture(kept, discarded, pictureCamera.value_or(outcome.Camera), surfaceColour,
                      *pngPath);
    pictureMs = Since(start);
  }
  report["timings_ms"] = { { "load", loadMs },       { "path", path },
                           { "cut", cut },           { "deformation", deformation },
                           { "picture", pictureMs }, { "score", scoreMs },
                           { "texture", textureMs },
                           { "total", Since(totalStart) } };
  if (const auto reportPath = parsed.Value("report"))
  {
    pvg::WriteTextFile(*reportPath, report.dump(2) + "\n");
  }
  std::cout << last.Mode << " cut: " << outcome.Pieces.size() << " piece(s), kept volume "
            << keptVolume << " of " << outcome.OriginalVolume << ", cut in " << cut << " ms\n";
  if (score)
  {
    std::cout << "score (intersection over union with the target " << *parsed.Value("target")
              << "): " << score->IntersectionOverUnion << "\n";
  }
  return pvg::cli::ExitSuccess;
}

const pvg::cli::Registration KnifeRegistration(
  { "knife", "cut, peel and deform a closed mesh by a stroke or replayed knife gestures", Usage,
    Knife });
}
