// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgFilterRun.h"

#include "pvgStudioKit.h"
#include "pvgStudioWorkflow.h"

#include <QRegularExpression>

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>

namespace pvg
{
FilterRun::FilterRun()
{
  this->Observer->SetCallback(&FilterRun::OnEvent);
  this->Observer->SetClientData(this);
}

FilterRun::~FilterRun() = default;

void FilterRun::watch(vtkAlgorithm* filter)
{
  this->watchErrors(filter);
  // The executive adds "Algorithm ... returned failure for request" after the filter's own
  // error: observed too (kept off the terminal), the filter's message stays the one shown.
  this->watchErrors(filter->GetExecutive());
  filter->AddObserver(vtkCommand::ProgressEvent, this->Observer);
}

void FilterRun::watchErrors(vtkObject* object)
{
  object->AddObserver(vtkCommand::ErrorEvent, this->Observer);
  object->AddObserver(vtkCommand::WarningEvent, this->Observer);
}

QString FilterRun::MessageOf(const char* eventText)
{
  QString text = QString::fromUtf8(eventText ? eventText : "").trimmed();
  // vtkErrorMacro writes "ClassName (0x55d0...): message" after a "ERROR: In file" line.
  static const QRegularExpression prefix("^(?:ERROR|Warning): In [^\\n]*\\n");
  text.remove(prefix);
  static const QRegularExpression object("^\\w+ \\((?:0x)?[0-9a-fA-F]+\\): ");
  text.remove(object);
  return text.simplified();
}

void FilterRun::OnEvent(vtkObject* caller, unsigned long event, void* clientData, void* callData)
{
  auto* self = static_cast<FilterRun*>(clientData);
  if (event == vtkCommand::ErrorEvent)
  {
    if (self->LastError.isEmpty()) // the first error of a run is its cause
    {
      self->LastError = MessageOf(static_cast<const char*>(callData));
    }
  }
  else if (event == vtkCommand::ProgressEvent && self->Host)
  {
    auto* filter = vtkAlgorithm::SafeDownCast(caller);
    const double fraction = callData ? *static_cast<double*>(callData) : 0.0;
    const char* stage = filter ? filter->GetProgressText() : nullptr;
    self->Host->showProgress(QString::fromUtf8(stage ? stage : ""), fraction);
  }
  // Warnings are observed only to keep them off the terminal.
}

bool FilterRun::update(vtkAlgorithm* filter, StudioHost* host, const QString& what, QString* error,
                       const std::function<QString()>& ownMessage)
{
  this->LastError.clear();
  this->Host = host;
  {
    BusyCursor busy;
    if (host)
    {
      host->showProgress(what, 0.0);
    }
    filter->Update();
    if (host)
    {
      host->showProgress(QString(), -1.0);
    }
  }
  this->Host = nullptr;
  QString message = this->LastError;
  if (message.isEmpty() && ownMessage)
  {
    message = ownMessage();
  }
  if (!message.isEmpty())
  {
    return Fail(error, QStringLiteral("%1: %2").arg(what, message));
  }
  return true;
}
}
