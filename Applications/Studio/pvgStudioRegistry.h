// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgStudioRegistry.h
 * @brief How a studio workflow registers: its name, command-line options, data and factory.
 *
 * Each workflow's .cxx holds one static pvg::StudioWorkflowRegistration (as each `pvg`
 * subcommand holds a pvg::cli::Registration, Applications/pvg/pvgCommand.h). The command line
 * (pvgStudioOptions), the usage text, the Workflow menu and the window's modes are all made
 * from the registry, so adding a workflow touches only its own files and one CMake list.
 */
#ifndef pvgStudioRegistry_h
#define pvgStudioRegistry_h

#include "pvgStudioWorkflow.h"

#include <QString>

#include <functional>
#include <memory>
#include <vector>

namespace pvg
{
/// One command-line option that belongs to a workflow; giving it selects the workflow.
struct StudioOption
{
  QString Name;            ///< "--stroke"
  QString Value;           ///< what its value is called in the usage ("FILE")
  QString Help;            ///< usage text; continuation lines are indented by the usage
  bool Repeatable = false; ///< may be given more than once (values kept in order)
  /// Checks one value; throws pvg::InputError with one line naming the option. May be empty.
  std::function<void(const QString& value)> Check;
};

/// What a workflow opens with when no FILE is given.
enum class StudioStartData
{
  DefaultHead,  ///< the default head; a batch run fails without it
  OptionalHead, ///< the default head if found; the workflow works without it
  Nothing       ///< no data (the workflow has a canvas of its own)
};

struct StudioWorkflowInfo
{
  QString Id;      ///< `--workflow ID` ("catcher")
  QString Title;   ///< the menu entry and dock title ("Volume catcher")
  QString Summary; ///< one line for --help
  int Order = 100; ///< place in the Workflow menu (lower first; the first is active at start)
  StudioStartData StartData = StudioStartData::DefaultHead;
  bool OpensVolumes = false; ///< the mode a volume opens in (until a mode is chosen)
  bool OpensMeshes = false;  ///< the mode a mesh opens in
  std::vector<StudioOption> Options;
  /// Checks the options given together (e.g. one that needs another); throws pvg::InputError.
  std::function<void(const WorkflowArguments&)> Validate;
  std::function<std::unique_ptr<StudioWorkflow>()> Create;
  /// A FILE this workflow opens itself rather than as a volume or mesh (an illustration model):
  /// true for such a file. The parser then gives FILE as the value of FileOption, which selects
  /// the workflow as the option would. May be empty.
  std::function<bool(const QString& file)> OwnsFile;
  QString FileOption; ///< the option FILE becomes ("--model")
};

/// Every registered workflow, sorted by Order then Id.
const std::vector<StudioWorkflowInfo>& StudioWorkflows();
/// The workflow registered as `id`, or nullptr.
const StudioWorkflowInfo* FindStudioWorkflow(const QString& id);
/// The registered ids, "a, b or c", for messages.
QString StudioWorkflowIds();

struct StudioWorkflowRegistration
{
  explicit StudioWorkflowRegistration(StudioWorkflowInfo info);
};
}

#endif
