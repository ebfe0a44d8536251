// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgStudioKit.h"

#include "pvgError.h"
#include "pvgMeshIO.h"
#include "pvgStudioWorkflow.h"

#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeySequence>
#include <QRegularExpression>
#include <QWidget>

#include <map>

namespace pvg
{
BusyCursor::BusyCursor()
{
  QApplication::setOverrideCursor(Qt::WaitCursor);
}

BusyCursor::~BusyCursor()
{
  QApplication::restoreOverrideCursor();
}

bool Fail(QString* error, const QString& message)
{
  if (error)
  {
    *error = message;
  }
  return false;
}

QList<QRegularExpressionMatch> AllMatches(const QRegularExpression& pattern, const QString& text)
{
  QList<QRegularExpressionMatch> matches;
  QRegularExpressionMatchIterator it = pattern.globalMatch(text);
  while (it.hasNext())
  {
    matches << it.next();
  }
  return matches;
}

QString ErrorText(const std::exception& e)
{
  return QString::fromStdString(OneLine(e.what()));
}

namespace
{
/// Every "*.ext" pattern of dialog filters, in order: "A (*.nii.gz *.nii);;B (*.vtp)" ->
/// .nii.gz .nii .vtp
QStringList FilterExtensions(const QString& filters)
{
  static const QRegularExpression pattern("\\*(\\.[A-Za-z0-9.]+)");
  QStringList extensions;
  for (const QRegularExpressionMatch& m : AllMatches(pattern, filters))
  {
    extensions << m.captured(1);
  }
  return extensions;
}
}

QString WithExtension(QString path, const QString& filter, const QStringList& extensions)
{
  for (const QString& e : extensions)
  {
    if (path.endsWith(e, Qt::CaseInsensitive))
    {
      return path;
    }
  }
  const QStringList chosen = FilterExtensions(filter);
  if (!chosen.isEmpty() && extensions.contains(chosen.first(), Qt::CaseInsensitive))
  {
    return path + chosen.first();
  }
  return path + extensions.value(0);
}

QString AskSavePath(StudioHost& host, const QString& title, const QString& filters)
{
  QString filter;
  const QString path = QFileDialog::getSaveFileName(host.dialogParent(), title,
                                                    host.lastDirectory(), filters, &filter);
  if (path.isEmpty())
  {
    return path;
  }
  host.setLastDirectory(QFileInfo(path).absolutePath());
  return WithExtension(path, filter, FilterExtensions(filters));
}

QString AskOpenPath(StudioHost& host, const QString& title, const QString& filters)
{
  const QString path =
    QFileDialog::getOpenFileName(host.dialogParent(), title, host.lastDirectory(), filters);
  if (!path.isEmpty())
  {
    host.setLastDirectory(QFileInfo(path).absolutePath());
  }
  return path;
}

QString MeshSaveFilters()
{
  static const std::map<std::string, QString> names = { { ".vtp", "VTK polydata" },
                                                        { ".stl", "STL" },
                                                        { ".obj", "OBJ" },
                                                        { ".ply", "PLY" },
                                                        { ".off", "OFF" } };
  QStringList filters;
  for (const std::string& extension : WritableMeshExtensions())
  {
    const auto name = names.find(extension);
    const QString e = QString::fromStdString(extension);
    filters
      << QStringLiteral("%1 (*%2)").arg(name != names.end() ? name->second : e.mid(1).toUpper(), e);
  }
  return filters.join(QStringLiteral(";;"));
}

void AddUndoRedoShortcuts(QWidget* panel, std::function<void()> undo, std::function<void()> redo)
{
  auto* undoAction = new QAction(QStringLiteral("Undo"), panel);
  undoAction->setShortcut(QKeySequence(QStringLiteral("Ctrl+Z")));
  auto* redoAction = new QAction(QStringLiteral("Redo"), panel);
  redoAction->setShortcuts(
    { QKeySequence(QStringLiteral("Ctrl+Shift+Z")), QKeySequence(QStringLiteral("Ctrl+Y")) });
  for (QAction* action : { undoAction, redoAction })
  {
    action->setShortcutContext(Qt::WindowShortcut);
    panel->addAction(action);
  }
  QObject::connect(undoAction, &QAction::triggered, panel, std::move(undo));
  QObject::connect(redoAction, &QAction::triggered, panel, std::move(redo));
}
}
