// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgIllustrateOutputs.h"

#include "pvgAtomicFile.h"
#include "pvgError.h"
#include "pvgOffscreenPicture.h"
#include "pvgSectionImage.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLImageDataWriter.h>

#include <algorithm>
#include <cmath>

namespace pvg
{
namespace cli
{
namespace
{
unsigned char Byte(float v)
{
  return static_cast<unsigned char>(std::clamp(std::lround(v), 0L, 255L));
}

vtkSmartPointer<vtkImageData> SectionImage(const IllustrationSection& s, bool labels)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(s.Width, s.Height, 1);
  vtkNew<vtkUnsignedCharArray> rgba;
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(s.Width) * s.Height);
  const SynthesisImage& colour = labels ? s.Labels : s.Colour;
  for (std::size_t i = 0; i < s.Region.size(); ++i)
  {
    const float* c = colour.Values.data() + 3 * i;
    const bool shown = s.SourceX[i] >= 0 && (!labels || c[0] + c[1] + c[2] > 0);
    rgba->SetTypedTuple(static_cast<vtkIdType>(i),
                        std::array<unsigned char, 4>{ Byte(c[0]), Byte(c[1]), Byte(c[2]),
                                                      static_cast<unsigned char>(shown ? 255 : 0) }
                          .data());
  }
  image->GetPointData()->SetScalars(rgba);
  return image;
}

void WriteImage(vtkImageData* image, AtomicFile& file)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(file.TemporaryPath().c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    throw Error(file.Destination() + ": cannot write the PNG image");
  }
  file.Commit();
}
}

void WriteIllustrationPNG(const SynthesisImage& rgb, const std::vector<unsigned char>* alpha,
                          bool topFirst, AtomicFile& file)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(rgb.Width, rgb.Height, 1);
  vtkNew<vtkUnsignedCharArray> pixels;
  const int c = alpha ? 4 : 3;
  pixels->SetNumberOfComponents(c);
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(rgb.PixelCount()));
  for (int y = 0; y < rgb.Height; ++y)
  {
    const int row = topFirst ? rgb.Height - 1 - y : y;
    for (int x = 0; x < rgb.Width; ++x)
    {
      const vtkIdType i = static_cast<vtkIdType>(row) * rgb.Width + x;
      const float* p = rgb.Pixel(x, y);
      for (int k = 0; k < 3; ++k)
      {
        pixels->SetTypedComponent(i, k, Byte(p[rgb.Channels >= 3 ? k : 0]));
      }
      if (alpha)
      {
        pixels->SetTypedComponent(i, 3, (*alpha)[static_cast<std::size_t>(y) * rgb.Width + x]);
      }
    }
  }
  image->GetPointData()->SetScalars(pixels);
  WriteImage(image, file);
}

void WriteSectionPNG(const IllustrationSection& section, AtomicFile& file)
{
  WriteImage(SectionImage(section, false), file);
}

void WriteLabelsPNG(const IllustrationSection& section, AtomicFile& file)
{
  WriteImage(SectionImage(section, true), file);
}

void WriteSourceMap(const IllustrationSection& s, double pixelWorld, AtomicFile& file)
{
  vtkNew<vtkImageData> image;
  SectionToImageData(s, pixelWorld, false, image);
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(file.TemporaryPath().c_str());
  if (writer->Write() != 1)
  {
    throw Error(file.Destination() + ": cannot write the source map");
  }
  file.Commit();
}

void WriteOpenedModelPNG(const IllustrationModel& model, const Stroke& stroke,
                         const IllustrationCut& cut, AtomicFile& file)
{
  const IllustrationSection& s = cut.Section;
  const double scale = 1 << s.Level;
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  Vec3 capCentre{ 0, 0, 0 }, capNormal{ 0, 0, 0 };
  double capArea = 0.0;
  vtkNew<vtkPoints> capPoints;
  vtkNew<vtkCellArray> capCells;
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetNumberOfComponents(2);
  for (const CutPiece& piece : cut.Cut.Pieces)
  {
    const IllustrationRegion& region = model.Regions[piece.Source];
    if (piece.Side < 0 || region.Parent >= 0)
    {
      continue; // the left part is thrown away; inner regions lie within the outer pieces
    }
    const IndexedMesh mesh = piece.Solid.ToIndexedMesh();
    vtkNew<vtkPoints> points;
    for (const Vec3& p : mesh.Points)
    {
      points->InsertNextPoint(p.data());
    }
    vtkNew<vtkCellArray> surface;
    for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
    {
      const auto& tri = mesh.Triangles[t];
      if (mesh.Patches.empty() || mesh.Patches[t] != CapPatch)
      {
        const vtkIdType ids[3] = { tri[0], tri[1], tri[2] };
        surface->InsertNextCell(3, ids);
        continue;
      }
      vtkIdType ids[3];
      for (int k = 0; k < 3; ++k)
      {
        const Vec3& p = mesh.Points[tri[k]];
        ids[k] = capPoints->InsertNextPoint(p.data());
        const auto uv = cut.Grid->ParameterOf(p);
        tcoords->InsertNextTuple2(uv[0] / (s.Width * scale), uv[1] / (s.Height * scale));
      }
      capCells->InsertNextCell(3, ids);
      const Vec3 a = mesh.Points[tri[0]], b = mesh.Points[tri[1]], c = mesh.Points[tri[2]];
      const Vec3 n = Cross(Sub(b, a), Sub(c, a)); // outward (twice the area)
      capNormal = Add(capNormal, n);
      const double area = Norm(n);
      capCentre = Add(capCentre, Scale(Add(Add(a, b), c), area / 3.0));
      capArea += area;
    }
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetPolys(surface);
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(data);
    normals->SetFeatureAngle(60);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(normals->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    const auto colour = ReferenceMeanColour(region.Texture);
    actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
    actor->GetProperty()->SetSpecular(0.2);
    renderer->AddActor(actor);
  }
  if (capArea <= 0.0)
  {
    throw InputError("the cut leaves no section to show");
  }
  capCentre = Scale(capCentre, 1.0 / capArea);
  vtkNew<vtkPolyData> caps;
  caps->SetPoints(capPoints);
  caps->SetPolys(capCells);
  caps->GetPointData()->SetTCoords(tcoords);
  vtkNew<vtkImageData> image;
  {
    image->SetDimensions(s.Width, s.Height, 1);
    vtkNew<vtkUnsignedCharArray> rgb;
    rgb->SetNumberOfComponents(3);
    rgb->SetNumberOfTuples(static_cast<vtkIdType>(s.Width) * s.Height);
    for (std::size_t i = 0; i < s.Region.size(); ++i)
    {
      rgb->SetTypedTuple(static_cast<vtkIdType>(i),
                         std::array<unsigned char, 3>{ Byte(s.Colour.Values[3 * i]),
                                                       Byte(s.Colour.Values[3 * i + 1]),
                                                       Byte(s.Colour.Values[3 * i + 2]) }
                           .data());
    }
    image->GetPointData()->SetScalars(rgb);
  }
  vtkNew<vtkTexture> texture;
  texture->SetInputData(image);
  texture->InterpolateOff();
  vtkNew<vtkPolyDataMapper> capMapper;
  capMapper->SetInputData(caps);
  vtkNew<vtkActor> capActor;
  capActor->SetMapper(capMapper);
  capActor->SetTexture(texture);
  capActor->GetProperty()->SetAmbient(0.35);
  capActor->GetProperty()->SetDiffuse(0.65);
  renderer->AddActor(capActor);

  // Look at the section from the side of the removed part, tilted back towards the stroke's
  // own view, so that both the cap and the outside show.
  const CameraFrame frame(stroke.Camera);
  const Vec3 towards =
    Normalized(Add(Scale(Normalized(capNormal), 0.8), Scale(frame.ViewDirection(), -0.6)));
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(capCentre.data());
  camera->SetPosition(Add(capCentre, towards).data());
  camera->SetViewUp(frame.Up().data());
  camera->SetViewAngle(30);
  renderer->ResetCamera();
  camera->Zoom(1.15);
  renderer->ResetCameraClippingRange();
  WritePicture(renderer, stroke.Camera.WindowSize[0], stroke.Camera.WindowSize[1], file);
}
}
}
