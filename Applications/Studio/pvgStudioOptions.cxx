// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgStudioOptions.h"

#include "pvgAnatomicalView.h"
#include "pvgError.h"
#include "pvgStudioRegistry.h"

#include <QRegularExpression>

namespace pvg
{
namespace
{
/// "  --name VALUE" padded to the help column, the help's lines indented under it.
QString UsageRow(const QString& option, const QString& help)
{
  constexpr int column = 21;
  QString row = QStringLiteral("  ") + option;
  row += row.size() < column ? QString(column - row.size(), ' ')
                             : QStringLiteral("\n") + QString(column, ' ');
  row += QString(help).replace('\n', QStringLiteral("\n") + QString(column, ' '));
  return row + '\n';
}

QString ValueOf(const QStringList& arguments, int& i, const QString& option)
{
  const QString& argument = arguments.at(i);
  const int equals = argument.indexOf('=');
  if (equals > 0)
  {
    return argument.mid(equals + 1);
  }
  if (i + 1 >= arguments.size())
  {
    throw InputError(option.toStdString() + ": needs a value");
  }
  return arguments.at(++i);
}

/// The registered workflow option called `name` and its workflow, or nulls.
std::pair<const StudioWorkflowInfo*, const StudioOption*> FindOption(const QString& name)
{
  for (const StudioWorkflowInfo& info : StudioWorkflows())
  {
    for (const StudioOption& option : info.Options)
    {
      if (option.Name == name)
      {
        return { &info, &option };
      }
    }
  }
  return { nullptr, nullptr };
}

QSize ParseSize(const QString& value)
{
  static const QRegularExpression pattern("^(\\d{2,5})[xX](\\d{2,5})$");
  const QRegularExpressionMatch match = pattern.match(value);
  const int width = match.hasMatch() ? match.captured(1).toInt() : 0;
  const int height = match.hasMatch() ? match.captured(2).toInt() : 0;
  if (width < 200 || height < 150 || width > 8192 || height > 8192)
  {
    throw InputError("--size: '" + value.toStdString() +
                     "' must be WIDTHxHEIGHT in pixels, at least 200x150 (e.g. 900x700)");
  }
  return QSize(width, height);
}
}

QString StudioUsage()
{
  QString usage = QStringLiteral(
    "usage: pvg-studio [FILE] [--preset NAME|FILE] [--view VIEW] [--workflow ID]\n"
    "                  [--size WxH] [--screenshot OUT.png] [--restore]\n"
    "                  [--measure-responsiveness OUT.json] [WORKFLOW OPTIONS]\n"
    "\n"
    "Shows a volume (volume rendered) or a surface mesh. With no FILE it opens the default\n"
    "head MRI (KmeansTest_T1UCharRaw.nii.gz) seen from the left. Volumes open in the volume\n"
    "catcher (draw around a structure to segment it), meshes in Inspect.\n"
    "\n");
  usage +=
    UsageRow(QStringLiteral("FILE"),
             QStringLiteral(".nii .nii.gz .nrrd .nhdr .mha .mhd .vti .vtk .slc, a DICOM folder,\n"
                            "a mesh: .vtp .stl .obj .ply .off, or a file a workflow opens\n"
                            "itself (an illustration model .json opens in Illustration)"));
  usage +=
    UsageRow(QStringLiteral("--preset NAME|FILE"),
             QStringLiteral("transfer function: a shipped preset name or a ParaView preset JSON"));
  usage +=
    UsageRow(QStringLiteral("--view VIEW"),
             QStringLiteral("left, right, anterior, posterior, superior or inferior (left)"));
  usage +=
    UsageRow(QStringLiteral("--workflow ID"),
             QStringLiteral("the mode to start in: %1\n(the data chooses: catcher for volumes)")
               .arg(StudioWorkflowIds()));
  usage +=
    UsageRow(QStringLiteral("--size WxH"), QStringLiteral("window size in pixels (1100x800)"));
  usage += UsageRow(QStringLiteral("--screenshot OUT"),
                    QStringLiteral("render the window once, write it to OUT (PNG) and quit"));
  usage +=
    UsageRow(QStringLiteral("--restore"),
             QStringLiteral("restore the newest autosaved session of a studio that did not quit\n"
                            "cleanly, without asking (its FILE; give no other FILE)"));
  usage += UsageRow(
    QStringLiteral("--measure-responsiveness OUT"),
    QStringLiteral("a benchmark: replay a stroke (--stroke FILE, else an ellipse) as mouse\n"
                   "events 20 ms apart, then a rotation; write the times to OUT (JSON)"));
  usage += UsageRow(QStringLiteral("--help"), QStringLiteral("this text"));
  for (const StudioWorkflowInfo& info : StudioWorkflows())
  {
    usage += QStringLiteral("\n%1 (--workflow %2): %3\n").arg(info.Title, info.Id, info.Summary);
    for (const StudioOption& option : info.Options)
    {
      const QString name = option.Value.isEmpty() ? option.Name : option.Name + ' ' + option.Value;
      usage += UsageRow(name, option.Help + (option.Repeatable ? " (repeatable)" : ""));
    }
  }
  usage += QStringLiteral(
    "\nA workflow's option selects that workflow. Bad input exits with status 2 and one line on\n"
    "stderr (in --screenshot mode).\n");
  return usage;
}

StudioOptions ParseStudioOptions(const QStringList& arguments)
{
  StudioOptions options;
  bool fileSeen = false;
  const StudioWorkflowInfo* owner = nullptr; // the workflow whose options were given
  QString firstOption;                       // the first of them, for messages
  for (int i = 1; i < arguments.size(); ++i)
  {
    const QString& argument = arguments.at(i);
    const QString name = argument.section('=', 0, 0);
    const auto [info, option] = FindOption(name);
    if (name == "--help" || name == "-h")
    {
      options.Help = true;
    }
    else if (name == "--preset")
    {
      options.Preset = ValueOf(arguments, i, name);
      if (options.Preset.isEmpty())
      {
        throw InputError("--preset: needs a preset name or file");
      }
    }
    else if (name == "--view")
    {
      options.View = ValueOf(arguments, i, name).toLower();
      ParseAnatomicalView(options.View.toStdString()); // throws, listing the names
    }
    else if (name == "--size")
    {
      options.Size = ParseSize(ValueOf(arguments, i, name));
    }
    else if (name == "--workflow")
    {
      options.Workflow = ValueOf(arguments, i, name).toLower();
      if (!FindStudioWorkflow(options.Workflow))
      {
        throw InputError("--workflow: '" + options.Workflow.toStdString() +
                         "' is not a workflow (" + StudioWorkflowIds().toStdString() + ")");
      }
    }
    else if (argument == "--restore")
    {
      options.Restore = true;
    }
    else if (name == "--measure-responsiveness")
    {
      options.Measure = ValueOf(arguments, i, name);
      if (!options.Measure.endsWith(".json", Qt::CaseInsensitive))
      {
        throw InputError("--measure-responsiveness: '" + options.Measure.toStdString() +
                         "' must name a .json file");
      }
    }
    else if (name == "--screenshot")
    {
      options.Screenshot = ValueOf(arguments, i, name);
      if (!options.Screenshot.endsWith(".png", Qt::CaseInsensitive))
      {
        throw InputError("--screenshot: '" + options.Screenshot.toStdString() +
                         "' must name a .png file");
      }
    }
    else if (option)
    {
      const QString value = option->Value.isEmpty() ? QString() : ValueOf(arguments, i, name);
      if (!option->Value.isEmpty() && value.isEmpty())
      {
        throw InputError(name.toStdString() + ": needs a value (" + option->Value.toStdString() +
                         ")");
      }
      if (owner && owner != info)
      {
        throw InputError(name.toStdString() + " (--workflow " + info->Id.toStdString() + ") and " +
                         firstOption.toStdString() + " (--workflow " + owner->Id.toStdString() +
                         ") belong to different workflows");
      }
      if (option->Check)
      {
        option->Check(value); // throws, naming the option
      }
      QStringList& values = options.Arguments[name];
      if (!option->Repeatable)
      {
        values.clear();
      }
      values << value;
      if (!owner)
      {
        owner = info;
        firstOption = name;
      }
    }
    else if (argument.startsWith('-') && argument.size() > 1)
    {
      throw InputError("unknown option '" + argument.toStdString() + "' (see --help)");
    }
    else if (fileSeen)
    {
      throw InputError("only one FILE can be opened, got '" + options.File.toStdString() +
                       "' and '" + argument.toStdString() + "'");
    }
    else
    {
      options.File = argument;
      fileSeen = true;
    }
  }
  // A FILE that a workflow opens itself (`pvg-studio egg.json`) is that workflow's FileOption.
  for (const StudioWorkflowInfo& info : StudioWorkflows())
  {
    if (!fileSeen || !info.OwnsFile || !info.OwnsFile(options.File))
    {
      continue;
    }
    if (options.Arguments.count(info.FileOption) > 0)
    {
      throw InputError("give the model once: FILE '" + options.File.toStdString() + "' and " +
                       info.FileOption.toStdString() + " both name one");
    }
    if (owner && owner != &info)
    {
      throw InputError("FILE '" + options.File.toStdString() + "' opens in --workflow " +
                       info.Id.toStdString() + ", but " + firstOption.toStdString() +
                       " belongs to --workflow " + owner->Id.toStdString());
    }
    for (const StudioOption& option : info.Options)
    {
      if (option.Name == info.FileOption && option.Check)
      {
        option.Check(options.File);
      }
    }
    options.Arguments[info.FileOption] = QStringList{ options.File };
    options.File.clear();
    fileSeen = false;
    if (!owner)
    {
      owner = &info;
      firstOption = info.FileOption;
    }
    break;
  }
  if (!options.Measure.isEmpty() && (!options.Screenshot.isEmpty() || options.Restore))
  {
    throw InputError("--measure-responsiveness runs the studio by itself: not with " +
                     std::string(options.Restore ? "--restore" : "--screenshot"));
  }
  if (options.Restore && fileSeen)
  {
    throw InputError("--restore opens the session's own file: give no FILE ('" +
                     options.File.toStdString() + "')");
  }
  if (owner)
  {
    if (options.Workflow.isEmpty())
    {
      options.Workflow = owner->Id;
    }
    else if (options.Workflow != owner->Id)
    {
      throw InputError(firstOption.toStdString() + ": belongs to --workflow " +
                       owner->Id.toStdString() + ", not --workflow " +
                       options.Workflow.toStdString());
    }
    if (owner->Validate)
    {
      owner->Validate(options.Arguments);
    }
  }
  return options;
}
}
