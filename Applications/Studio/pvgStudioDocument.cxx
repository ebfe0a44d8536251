// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgStudioDocument.h"

#include <vtkImageData.h>
#include <vtkPolyData.h>

namespace pvg
{
StudioDocument::StudioDocument(QObject* parent)
  : QObject(parent)
{
}

StudioDocument::~StudioDocument() = default;

vtkImageData* StudioDocument::volume() const
{
  return this->Volume;
}

vtkPolyData* StudioDocument::mesh() const
{
  return this->Mesh;
}

void StudioDocument::set(const QString& path, vtkImageData* volume, vtkPolyData* mesh)
{
  this->Path = path;
  this->Volume = volume;
  this->Mesh = mesh;
  ++this->Revision;
  emit this->changed();
}
}
