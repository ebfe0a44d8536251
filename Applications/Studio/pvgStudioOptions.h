// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStudioOptions.h
 * @brief The command line of pvg-studio.
 *
 *   pvg-studio [FILE] [--preset NAME|FILE] [--view VIEW] [--workflow ID] [--size WxH]
 *              [--screenshot OUT.png] [--restore] [--measure-responsiveness OUT.json]
 *              [the options of the registered workflows]
 *
 * The studio's own options are parsed here; every other option belongs to a registered
 * workflow (pvgStudioRegistry.h), which lists it, checks its values and runs it. Giving a
 * workflow's option selects that workflow.
 */
#ifndef pvgStudioOptions_h
#define pvgStudioOptions_h

#include "pvgStudioWorkflow.h"

#include <QSize>
#include <QString>
#include <QStringList>

namespace pvg
{
struct StudioOptions
{
  QString File;   ///< "" opens what the workflow starts with (StudioStartData)
  QString Preset; ///< "" lets the volume choose
  QString View = "left";
  QSize Size{ 1100, 800 };     ///< of the whole window
  QString Screenshot;          ///< "" runs interactively
  QString Workflow;            ///< a registered id, or "" (the data chooses)
  WorkflowArguments Arguments; ///< the workflow's own options as given
  bool Restore = false;        ///< restore the newest orphaned session without asking
  QString Measure;             ///< --measure-responsiveness OUT.json ("" runs normally)
  bool Help = false;
};

/// The usage text printed by --help, with every registered workflow's options.
QString StudioUsage();

/// Parses arguments (argv[0] first, as QCoreApplication::arguments gives them). Throws
/// pvg::InputError with one line naming the option and the problem.
StudioOptions ParseStudioOptions(const QStringList& arguments);
}

#endif
