// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStudioDocument.h
 * @brief The data the studio has open: one volume or one mesh, its path, and a revision.
 *
 * One document per window. Whoever opens data (the File menu, a drop, a workflow) goes through
 * the window, which replaces the document's data and emits changed() once; the window passes
 * the change to every workflow (StudioWorkflow::documentChanged), active or not, so no
 * workflow keeps results made on data that is no longer shown. The revision grows with every
 * change: a result can remember the revision it was made on and refuse to be saved on another.
 */
#ifndef pvgStudioDocument_h
#define pvgStudioDocument_h

#include <QObject>
#include <QString>

#include <vtkSmartPointer.h>

class vtkImageData;
class vtkPolyData;

namespace pvg
{
class StudioDocument : public QObject
{
  Q_OBJECT

public:
  explicit StudioDocument(QObject* parent = nullptr);
  ~StudioDocument() override;

  /// The path the data was read from ("" when nothing is open).
  const QString& path() const { return this->Path; }
  /// The volume shown, or nullptr.
  vtkImageData* volume() const;
  /// The mesh shown, or nullptr.
  vtkPolyData* mesh() const;
  /// Grows by one with every change (0: nothing was ever opened).
  unsigned long revision() const { return this->Revision; }

  /// Replaces the data (one of volume and mesh, or neither) and emits changed().
  void set(const QString& path, vtkImageData* volume, vtkPolyData* mesh);

signals:
  void changed();

private:
  QString Path;
  vtkSmartPointer<vtkImageData> Volume;
  vtkSmartPointer<vtkPolyData> Mesh;
  unsigned long Revision = 0;
};
}

#endif
