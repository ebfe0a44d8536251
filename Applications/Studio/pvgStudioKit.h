// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStudioKit.h
 * @brief Small helpers every studio workflow uses: the busy cursor, failing with a message,
 *        save dialogs that add the extension, undo/redo shortcuts on a panel.
 */
#ifndef pvgStudioKit_h
#define pvgStudioKit_h

#include <QString>
#include <QStringList>

#include <exception>
#include <functional>

class QRegularExpression;
class QRegularExpressionMatch;
class QWidget;
template<typename T>
class QList;

namespace pvg
{
class StudioHost;

/// Shows the wait cursor while a synchronous run lasts, however it ends.
class BusyCursor
{
public:
  BusyCursor();
  ~BusyCursor();
  BusyCursor(const BusyCursor&) = delete;
  BusyCursor& operator=(const BusyCursor&) = delete;
};

/// Sets `*error` (when given) to `message` and returns false: `return Fail(error, "...");`.
bool Fail(QString* error, const QString& message);

/// Every match of `pattern` in `text`, in order.
QList<QRegularExpressionMatch> AllMatches(const QRegularExpression& pattern, const QString& text);

/// An exception's text as one line, for the status bar.
QString ErrorText(const std::exception& e);

/**
 * `path` with an extension: unchanged when it already ends in one of `extensions`, otherwise
 * with the first pattern of the chosen dialog `filter` ("NIfTI (*.nii.gz *.nii)" -> ".nii.gz")
 * when that is one of `extensions`, else with the first of `extensions`.
 */
QString WithExtension(QString path, const QString& filter, const QStringList& extensions);

/**
 * Asks where to save (a file dialog starting in the host's last folder) and returns the path
 * with its extension added (WithExtension), or "" when cancelled. `filters` are Qt dialog
 * filters ("VTK polydata (*.vtp);;STL (*.stl)"); the extensions are read from them. The
 * chosen folder becomes the host's last folder.
 */
QString AskSavePath(StudioHost& host, const QString& title, const QString& filters);
/// The same for opening an existing file.
QString AskOpenPath(StudioHost& host, const QString& title, const QString& filters);

/// The dialog filters for every mesh format the studio writes ("VTK polydata (*.vtp);;...").
QString MeshSaveFilters();

/// Adds Undo (Ctrl+Z) and Redo (Ctrl+Shift+Z, Ctrl+Y) shortcuts to a panel: active while the
/// panel is shown, that is while its workflow is active.
void AddUndoRedoShortcuts(QWidget* panel, std::function<void()> undo, std::function<void()> redo);
}

#endif
