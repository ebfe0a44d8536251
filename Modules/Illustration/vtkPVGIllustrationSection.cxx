// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVGIllustrationSection.h"

#include "pvgError.h"
#include "pvgFilterError.h"
#include "pvgIllustrationModel.h"
#include "pvgIllustrationSection.h"
#include "pvgPolyDataMesh.h"
#include "pvgSectionImage.h"
#include "vtkPVGStroke.h"

#include "vtkDataObject.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

vtkStandardNewMacro(vtkPVGIllustrationSection);
vtkCxxSetObjectMacro(vtkPVGIllustrationSection, Stroke, vtkPVGStroke);

// The model and its analysis, kept while the file and the options stay the same.
struct vtkPVGIllustrationSection::Cache
{
  std::string File;
  std::filesystem::file_time_type Time;
  bool Coarse = false;
  double PixelSize = 0.0;
  std::unique_ptr<pvg::IllustrationModel> Model;
  std::unique_ptr<pvg::PreparedIllustration> Prepared;
};

vtkPVGIllustrationSection::vtkPVGIllustrationSection()
  : PixelSize(pvg::SectionOptions().PixelSize)
  , Prepared(new Cache)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

vtkPVGIllustrationSection::~vtkPVGIllustrationSection()
{
  this->SetStroke(nullptr);
}

void vtkPVGIllustrationSection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ModelFileName: " << this->ModelFileName << "\n";
  os << indent << "Stroke: " << this->Stroke << "\n";
  os << indent << "PixelSize: " << this->PixelSize << "\n";
  os << indent << "Coarse: " << this->Coarse << "\n";
}

vtkMTimeType vtkPVGIllustrationSection::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->Stroke)
  {
    time = std::max(time, this->Stroke->GetMTime());
  }
  return time;
}

vtkImageData* vtkPVGIllustrationSection::GetOutput()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(0));
}

vtkPolyData* vtkPVGIllustrationSection::GetPiecesOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkPVGIllustrationSection::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

vtkTypeBool vtkPVGIllustrationSection::ProcessRequest(vtkInformation* request,
                                                      vtkInformationVector** inputVector,
                                                      vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestData(request, inputVector, outputVector);
  }
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_INFORMATION()))
  {
    // The extent is known only after the cut: every update produces the whole section.
    vtkInformation* info = outputVector->GetInformationObject(0);
    info->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
    return 1;
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkPVGIllustrationSection::RequestData(vtkInformation*, vtkInformationVector**,
                                           vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(outputVector, 0);
  vtkPolyData* pieces = vtkPolyData::GetData(outputVector, 1);
  return pvg::RunRequest(this, outputVector, this->ErrorMessage, [&]() {
    if (this->ModelFileName.empty())
    {
      throw pvg::InputError("illustration section: no model file");
    }
    if (!this->Stroke)
    {
      throw pvg::InputError("illustration section: no stroke");
    }
    std::error_code error;
    const auto time = std::filesystem::last_write_time(this->ModelFileName, error);
    Cache& cache = *this->Prepared;
    if (!cache.Prepared || cache.File != this->ModelFileName || cache.Time != time ||
        cache.Coarse != this->Coarse || cache.PixelSize != this->PixelSize)
    {
      cache.Prepared.reset();
      cache.Model =
        std::make_unique<pvg::IllustrationModel>(pvg::ReadIllustrationModel(this->ModelFileName));
      pvg::IllustrationOptions options;
      options.Section.PixelSize = this->PixelSize;
      options.Coarse = this->Coarse;
      cache.Prepared = std::make_unique<pvg::PreparedIllustration>(*cache.Model, options);
      cache.File = this->ModelFileName;
      cache.Time = time;
      cache.Coarse = this->Coarse;
      cache.PixelSize = this->PixelSize;
    }
    this->UpdateProgress(0.05);
    const pvg::IllustrationCut cut =
      pvg::CutIllustration(*cache.Prepared, this->Stroke->GetStroke(), "stroke");
    const pvg::IllustrationSection& s = cut.Section;
    pvg::SectionToImageData(s, cut.Grid->PixelWorld(), true, image);
    pvg::CutResultToPolyData(cut.Cut, pieces);
    this->UpdateProgress(1.0);
  });
}
