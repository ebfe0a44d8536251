// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGMeshWriter.h"

#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgMeshIO.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPVGMeshWriter);

vtkPVGMeshWriter::vtkPVGMeshWriter()
{
  this->SetNumberOfOutputPorts(0);
}

vtkPVGMeshWriter::~vtkPVGMeshWriter()
{
  this->SetFileName(nullptr);
}

bool vtkPVGMeshWriter::Write()
{
  this->ErrorMessage.clear();
  this->Written = false;
  if (this->GetNumberOfInputConnections(0) < 1)
  {
    this->ErrorMessage =
      std::string(this->FileName ? this->FileName : "mesh") + ": no input to write";
    vtkErrorMacro(<< this->ErrorMessage);
    return false;
  }
  // A write is asked for each time, even if nothing changed since the last one.
  this->Modified();
  this->Update();
  if (!this->Written && this->ErrorMessage.empty())
  {
    // The executive did not run RequestData: a filter upstream failed and said why.
    this->ErrorMessage = std::string(this->FileName ? this->FileName : "mesh") +
      ": nothing written (the filter upstream failed)";
  }
  return this->Written;
}

int vtkPVGMeshWriter::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                  vtkInformationVector*)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  const std::string path = this->FileName ? this->FileName : "";
  try
  {
    if (path.empty())
    {
      throw pvg::Error("mesh: no file name to write to");
    }
    pvg::WriteMesh(path, input);
    this->Written = true;
  }
  catch (const pvg::Error& e)
  {
    return pvg::FailRequest(this, nullptr, this->ErrorMessage, e.what());
  }
  return 1;
}

void vtkPVGMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}
