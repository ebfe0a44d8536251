// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGKnifeCut.h"

#include "pvgAtomicFile.h"
#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgKnifePieces.h"
#include "pvgKnifeScript.h"
#include "pvgKnifeSession.h"
#include "pvgPolyDataMesh.h"
#include "vtkPVGStroke.h"

#include "vtkCellData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <algorithm>

vtkStandardNewMacro(vtkPVGKnifeCut);
vtkCxxSetObjectMacro(vtkPVGKnifeCut, Stroke, vtkPVGStroke);

vtkPVGKnifeCut::vtkPVGKnifeCut()
{
  this->SetNumberOfOutputPorts(2);
}

vtkPVGKnifeCut::~vtkPVGKnifeCut()
{
  this->SetStroke(nullptr);
}

void vtkPVGKnifeCut::SetScriptText(const std::string& text)
{
  if (text != this->ScriptText)
  {
    this->ScriptText = text;
    this->Modified();
  }
}

bool vtkPVGKnifeCut::LoadScript(const char* path)
{
  try
  {
    this->SetScriptText(pvg::ReadTextFile(path ? path : ""));
    return true;
  }
  catch (const pvg::Error& e)
  {
    this->ErrorMessage = pvg::OneLine(e.what());
    vtkErrorMacro(<< this->ErrorMessage);
    return false;
  }
}

vtkMTimeType vtkPVGKnifeCut::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->Stroke)
  {
    time = std::max(time, this->Stroke->GetMTime());
  }
  return time;
}

int vtkPVGKnifeCut::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* kept = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* discarded = vtkPolyData::GetData(outputVector, 1);
  this->Mode.clear();
  this->Radius = this->PathLength = this->OriginalVolume = 0.0;
  return pvg::RunRequest(this, outputVector, this->ErrorMessage, [&]() {
    if (!input)
    {
      throw pvg::InputError("knife: no mesh to cut");
    }
    const pvg::SolidMesh model =
      pvg::SolidMesh::FromIndexedMesh(pvg::IndexedMeshFromPolyData(input, "mesh"), "mesh");
    pvg::KnifeOutcome outcome;
    if (!this->ScriptText.empty())
    {
      const pvg::KnifeScript script = pvg::ParseKnifeScript(this->ScriptText, "script");
      outcome = pvg::ReplayKnifeScript(model, script, "script");
    }
    else if (this->Stroke)
    {
      outcome = pvg::StrokeKnifeCut(model, this->Stroke->GetStroke());
    }
    else
    {
      throw pvg::InputError("knife: no script and no stroke");
    }
    this->UpdateProgress(0.9);
    pvg::KnifePiecesToPolyData(outcome, true, kept);
    pvg::KnifePiecesToPolyData(outcome, false, discarded);
    const pvg::KnifeCutRecord& last = outcome.Cuts.back();
    this->Mode = last.Mode;
    this->Radius = last.R;
    this->PathLength = last.PathLength;
    this->OriginalVolume = outcome.OriginalVolume;
  });
}

void vtkPVGKnifeCut::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Stroke: " << this->Stroke << "\n";
  os << indent << "ScriptText: " << this->ScriptText.size() << " characters\n";
  os << indent << "Mode: " << this->Mode << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "PathLength: " << this->PathLength << "\n";
}
