// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgStudioSession.h"

#include "pvgAtomicFile.h"
#include "pvgError.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QRegularExpression>

#include <algorithm>
#include <cerrno>

#include <signal.h>

namespace pvg
{
namespace
{
/// Whether a process with this id exists (kill with signal 0 checks without sending one; EPERM
/// means it exists under another user).
bool ProcessRuns(long long pid)
{
  if (pid <= 0)
  {
    return false;
  }
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}
}

QString StudioSessionFolder()
{
  const QString forced = qEnvironmentVariable("PVG_STUDIO_STATE_DIR");
  if (!forced.isEmpty())
  {
    return forced;
  }
  const QString state = qEnvironmentVariable("XDG_STATE_HOME");
  // The specification says a relative XDG_STATE_HOME is invalid and must be ignored.
  if (!state.isEmpty() && QDir::isAbsolutePath(state))
  {
    return QDir(state).filePath(QStringLiteral("pvg-studio"));
  }
  return QDir(QDir::homePath()).filePath(QStringLiteral(".local/state/pvg-studio"));
}

QString StudioSessionPath(long long pid)
{
  return QDir(StudioSessionFolder()).filePath(QStringLiteral("session-%1.json").arg(pid));
}

QStringList OrphanStudioSessions()
{
  const QDir folder(StudioSessionFolder());
  const QRegularExpression name(QStringLiteral("^session-(\\d+)\\.json$"));
  QFileInfoList found;
  for (const QFileInfo& file :
       folder.entryInfoList({ QStringLiteral("session-*.json") }, QDir::Files))
  {
    const QRegularExpressionMatch match = name.match(file.fileName());
    if (match.hasMatch() && !ProcessRuns(match.captured(1).toLongLong()))
    {
      found << file;
    }
  }
  std::sort(found.begin(), found.end(), [](const QFileInfo& a, const QFileInfo& b) {
    return a.lastModified() > b.lastModified();
  });
  QStringList paths;
  for (const QFileInfo& file : found)
  {
    paths << file.absoluteFilePath();
  }
  return paths;
}

void WriteStudioSession(const QString& path, const QJsonObject& session)
{
  const QString folder = QFileInfo(path).absolutePath();
  if (!QDir().mkpath(folder))
  {
    throw Error(folder.toStdString() + ": cannot create the session folder");
  }
  WriteTextFile(path.toStdString(), QJsonDocument(session).toJson().toStdString());
}

QJsonObject ReadStudioSession(const QString& path)
{
  const std::string text = ReadTextFile(path.toStdString());
  QJsonParseError parse;
  const QJsonDocument json = QJsonDocument::fromJson(QByteArray::fromStdString(text), &parse);
  if (parse.error != QJsonParseError::NoError)
  {
    throw InputError(path.toStdString() + ": not JSON (" + parse.errorString().toStdString() + ")");
  }
  if (!json.isObject() ||
      json.object().value(QStringLiteral("format")).toString() != StudioSessionFormat())
  {
    throw InputError(path.toStdString() + ": not a pvg-studio session file");
  }
  return json.object();
}
}
