#include "vtkPVGContourStackReader.h"

#include "pvgContourStack.h"
#include "pvgError.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPVGContourStackReader);

vtkPVGContourStackReader::vtkPVGContourStackReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkPVGContourStackReader::~vtkPVGContourStackReader()
{
  this->SetFileName(nullptr);
}

int vtkPVGContourStackReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->ErrorText.clear();
  if (!this->FileName)
  {
    this->ErrorText = "no file name";
    vtkErrorMacro(<< this->ErrorText);
    return 1;
  }
  try
  {
    pvg::ContourStackToPolyData(pvg::ReadContourStackFile(this->FileName), output);
  }
  catch (const pvg::Error& e)
  {
    this->ErrorText = pvg::OneLine(e.what());
    vtkErrorMacro(<< this->ErrorText);
    output->Initialize();
  }
  return 1;
}

void vtkPVGContourStackReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
