// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgFilterError.h"

#include "pvgVTKErrorCatcher.h"

#include <vtkAlgorithm.h>
#include <vtkCommand.h>
#include <vtkDataObject.h>
#include <vtkDemandDrivenPipeline.h>
#include <vtkExecutive.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkOutputWindow.h>
#include <vtkSetGet.h>

#include <cstring>

namespace pvg
{
namespace
{
// After a RequestData returns 0, VTK 9.1's executive raises its own error, "Algorithm ...
// returned failure for request: " and a dump of the request, on the executive. The filter has
// already said why in one line; this observer keeps the dump off the output window and passes
// any other executive error on to it.
class ExecutiveFailureFilter : public vtkCommand
{
public:
  static ExecutiveFailureFilter* New() { return new ExecutiveFailureFilter; }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    const char* text = static_cast<const char*>(callData);
    if (text && !std::strstr(text, "returned failure for request"))
    {
      vtkOutputWindow::GetInstance()->DisplayErrorText(text);
    }
  }
};

void QuietExecutiveFailure(vtkAlgorithm* filter)
{
  static vtkNew<ExecutiveFailureFilter> quiet;
  vtkExecutive* executive = filter ? filter->GetExecutive() : nullptr;
  if (executive && !executive->HasObserver(vtkCommand::ErrorEvent, quiet))
  {
    executive->AddObserver(vtkCommand::ErrorEvent, quiet);
  }
}
}

int FailRequest(vtkAlgorithm* filter, vtkInformationVector* outputs, std::string& message,
                const std::string& text)
{
  message = OneLine(text);
  if (message.empty())
  {
    message = "failed";
  }
  for (int i = 0; outputs && i < outputs->GetNumberOfInformationObjects(); ++i)
  {
    vtkInformation* info = outputs->GetInformationObject(i);
    if (vtkDataObject* output = info ? info->Get(vtkDataObject::DATA_OBJECT()) : nullptr)
    {
      output->Initialize();
      // Not marked as generated: a later Update runs the filter again (and fails again until
      // its input is fixed) instead of passing the empty output downstream as up to date.
      info->Set(vtkDemandDrivenPipeline::DATA_NOT_GENERATED(), 1);
    }
  }
  if (vtkObject::GetGlobalWarningDisplay())
  {
    // vtkErrorMacro with the filter as its object: ErrorEvent on the filter, or the output window.
    vtkErrorWithObjectMacro(filter, << message);
  }
  else if (filter)
  {
    // Display is off (pvg and pvg-studio turn it off to keep VTK's own chatter from stderr):
    // nothing is printed, but observers still get the ErrorEvent, as they must to stop.
    filter->InvokeEvent(vtkCommand::ErrorEvent, const_cast<char*>(message.c_str()));
  }
  QuietExecutiveFailure(filter);
  return 0;
}

FilterErrorObserver::FilterErrorObserver()
  : Collector(vtkSmartPointer<ErrorCollector>::New())
{
}

FilterErrorObserver::FilterErrorObserver(vtkObject* object)
  : FilterErrorObserver()
{
  this->Observe(object);
}

FilterErrorObserver::~FilterErrorObserver()
{
  for (int i = 0; i < this->Count; ++i)
  {
    this->Objects[i]->RemoveObserver(this->Tags[i]);
  }
}

void FilterErrorObserver::Observe(vtkObject* object)
{
  if (!object || this->Count > 14)
  {
    throw Error("FilterErrorObserver: no object, or more than 8 objects to observe");
  }
  this->Add(object);
  if (auto* algorithm = vtkAlgorithm::SafeDownCast(object))
  {
    this->Add(algorithm->GetExecutive());
  }
}

void FilterErrorObserver::Add(vtkObject* object)
{
  this->Objects[this->Count] = object;
  this->Tags[this->Count] = object->AddObserver(vtkCommand::ErrorEvent, this->Collector);
  ++this->Count;
}

bool FilterErrorObserver::HasError() const
{
  return this->Collector->HasError;
}

std::string FilterErrorObserver::Message() const
{
  return this->Collector->HasError ? this->Collector->FirstError : std::string();
}

void FilterErrorObserver::Clear()
{
  this->Collector->HasError = false;
  this->Collector->FirstError.clear();
  this->Collector->FirstErrorWarning.clear();
}

void FilterErrorObserver::ThrowIfError(const std::string& context) const
{
  if (this->HasError())
  {
    throw InputError(context.empty() ? this->Message() : context + ": " + this->Message());
  }
}
}
