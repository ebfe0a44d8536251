// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStudioSession.h
 * @brief The studio's autosaved session and its recovery after a crash.
 *
 * While the studio runs interactively it writes its session (the opened file, the preset, the
 * active workflow and each workflow's StudioWorkflow::sessionState) every few seconds when it
 * changed, atomically, to session-<pid>.json in a per-user folder: $PVG_STUDIO_STATE_DIR when
 * set (tests), else $XDG_STATE_HOME/pvg-studio, else ~/.local/state/pvg-studio (the XDG base
 * directory specification's place for state that should survive a restart). A clean exit
 * removes the file; a crash or a kill leaves it, and the next start offers to restore the
 * newest session whose process is no longer running (--restore restores without asking).
 */
#ifndef pvgStudioSession_h
#define pvgStudioSession_h

#include <QJsonObject>
#include <QString>
#include <QStringList>

namespace pvg
{
/// The folder sessions are written to (not created here).
QString StudioSessionFolder();

/// The session file of the process `pid` in StudioSessionFolder().
QString StudioSessionPath(long long pid);

/// Session files of processes that are no longer running, newest first.
QStringList OrphanStudioSessions();

/// Writes a session atomically, creating the folder. Throws pvg::Error naming the file.
void WriteStudioSession(const QString& path, const QJsonObject& session);

/// Reads a session file. Throws pvg::InputError (one line naming the file) when it cannot be
/// read or is not a pvg-studio session.
QJsonObject ReadStudioSession(const QString& path);

/// The format tag every session file carries ("format": this).
inline QString StudioSessionFormat()
{
  return QStringLiteral("pvg-studio-session");
}
}

#endif
