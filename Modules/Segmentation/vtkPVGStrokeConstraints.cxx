// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGStrokeConstraints.h"

#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgStrokeConstraints.h"
#include "vtkPVGStroke.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

vtkStandardNewMacro(vtkPVGStrokeConstraints);
vtkCxxSetObjectMacro(vtkPVGStrokeConstraints, Stroke, vtkPVGStroke);

vtkPVGStrokeConstraints::~vtkPVGStrokeConstraints()
{
  this->SetStroke(nullptr);
}

vtkMTimeType vtkPVGStrokeConstraints::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  return this->Stroke ? std::max(t, this->Stroke->GetMTime()) : t;
}

int vtkPVGStrokeConstraints::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                         vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->ErrorMessage.clear();
  try
  {
    if (!this->Stroke)
    {
      throw pvg::InputError("no stroke is set");
    }
    if (!input || input->GetNumberOfPoints() < 2)
    {
      throw pvg::InputError("the path has fewer than 2 points");
    }
    double offset = this->Offset;
    if (offset <= 0.0)
    {
      vtkDataArray* r = input->GetFieldData()->GetArray("BlurRadius");
      if (!r)
      {
        throw pvg::InputError("no Offset set and no BlurRadius in the path's field data");
      }
      offset = 2.0 * r->GetTuple1(0);
    }
    std::vector<pvg::Vec3> path(static_cast<std::size_t>(input->GetNumberOfPoints()));
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
    {
      input->GetPoint(i, path[i].data());
    }
    const pvg::Stroke& stroke = this->Stroke->GetStroke();
    const bool closed = stroke.IsClosed();
    const bool insideOnRight = !closed || pvg::IsClockwise(stroke.Points);
    const pvg::StrokeConstraints c =
      pvg::OffsetPath(path, closed, insideOnRight, stroke.Camera, offset);

    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> verts;
    vtkNew<vtkUnsignedCharArray> label;
    label->SetName("Constraint");
    auto add = [&](const std::vector<pvg::Vec3>& list, unsigned char value) {
      for (const pvg::Vec3& p : list)
      {
        const vtkIdType id = points->InsertNextPoint(p.data());
        verts->InsertNextCell(1, &id);
        label->InsertNextValue(value);
      }
    };
    add(c.Foreground, 1);
    add(c.Background, 2);
    output->SetPoints(points);
    output->SetVerts(verts);
    output->GetPointData()->SetScalars(label);
  }
  catch (const pvg::Error& e)
  {
    return pvg::FailRequest(this, outputVector, this->ErrorMessage, e.what());
  }
  return 1;
}

void vtkPVGStrokeConstraints::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Stroke: " << this->Stroke << "\n";
  os << indent << "Offset: " << this->Offset << (this->Offset == 0 ? " (2 x BlurRadius)" : "")
     << "\n";
}
