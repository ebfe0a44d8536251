// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgProgressBar.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>

#include <cstdio>
#include <unistd.h>

namespace pvg
{
namespace cli
{
ProgressBar::ProgressBar(std::string label)
  : Label(std::move(label))
  , Enabled(::isatty(STDERR_FILENO) != 0)
{
}

ProgressBar::~ProgressBar()
{
  if (this->Watched)
  {
    this->Watched->RemoveObserver(this->Observer);
  }
  this->Done();
}

void ProgressBar::Watch(vtkAlgorithm* algorithm)
{
  if (!this->Enabled || !algorithm)
  {
    return;
  }
  vtkNew<vtkCallbackCommand> callback;
  callback->SetClientData(this);
  callback->SetCallback([](vtkObject* caller, unsigned long, void* self, void*) {
    static_cast<ProgressBar*>(self)->Update(static_cast<vtkAlgorithm*>(caller)->GetProgress());
  });
  this->Watched = algorithm;
  this->Observer = algorithm->AddObserver(vtkCommand::ProgressEvent, callback);
}

void ProgressBar::Update(double fraction)
{
  if (!this->Enabled)
  {
    return;
  }
  const int width = 30;
  const int filled = static_cast<int>(fraction * width + 0.5);
  if (filled == this->Drawn)
  {
    return;
  }
  this->Drawn = filled;
  std::fprintf(stderr, "\r%s [%.*s%*s] %3d%%", this->Label.c_str(), filled,
               "##############################", width - filled, "",
               static_cast<int>(fraction * 100 + 0.5));
  std::fflush(stderr);
}

void ProgressBar::Done()
{
  if (this->Enabled && this->Drawn >= 0)
  {
    std::fprintf(stderr, "\r%*s\r", static_cast<int>(this->Label.size()) + 40, "");
    std::fflush(stderr);
    this->Drawn = -1;
  }
}
}
}
