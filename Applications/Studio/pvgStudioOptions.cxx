#include "pvgStudioOptions.h"

#include "pvgAnatomicalView.h"
#include "pvgError.h"

#include <QRegularExpression>

namespace pvg
{
QString StudioUsage()
{
  return QStringLiteral(
    "usage: pvg-studio [FILE] [--preset NAME|FILE] [--view VIEW] [--workflow NAME]\n"
    "                  [--stroke STROKE.json]... [--contours STACK.json [--choose I]]\n"
    "                  [--script SKETCH.json] [--save-script OUT.json]\n"
    "                  [--size WxH] [--screenshot OUT.png]\n"
    "\n"
    "Shows a volume (volume rendered) or a surface mesh. With no FILE it opens the default\n"
    "head MRI (KmeansTest_T1UCharRaw.nii.gz) seen from the left. Volumes open in the volume\n"
    "catcher (draw around a structure to segment it), meshes in Inspect.\n"
    "\n"
    "  FILE               .nii .nii.gz .nrrd .nhdr .mha .mhd .vti .vtk .slc, a DICOM folder,\n"
    "                     or a mesh: .vtp .stl .obj .ply .off\n"
    "  --preset NAME|FILE transfer function: a shipped preset name or a ParaView preset JSON\n"
    "  --view VIEW        left, right, anterior, posterior, superior or inferior (left)\n"
    "  --workflow NAME    catcher, topology, sketch or inspect (catcher for volumes)\n"
    "  --stroke FILE      run a stroke JSON file through the volume catcher as if it had been\n"
    "                     drawn (the view takes the stroke's camera); repeat to add strokes\n"
    "  --contours FILE    load a contour stack JSON into the contour topology workflow,\n"
    "                     enumerate its topologies and show the best (implies --workflow topology)\n"
    "  --choose I         with --contours: show candidate I instead (0 is the best)\n"
    "  --script FILE      replay a sketch script (pvg sketch's JSON) in the sketch workflow\n"
    "                     as if it had been drawn (implies --workflow sketch)\n"
    "  --save-script OUT  write what the sketch workflow recorded to OUT (JSON) when the\n"
    "                     studio quits (after the screenshot with --screenshot)\n"
    "  --size WxH         window size in pixels (1100x800)\n"
    "  --screenshot OUT   render the window once, write it to OUT (PNG) and quit\n"
    "  --help             this text\n"
    "\n"
    "Bad input exits with status 2 and one line on stderr (in --screenshot mode).\n");
}

namespace
{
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
}

StudioOptions ParseStudioOptions(const QStringList& arguments)
{
  StudioOptions options;
  bool fileSeen = false;
  for (int i = 1; i < arguments.size(); ++i)
  {
    const QString& argument = arguments.at(i);
    const QString name = argument.section('=', 0, 0);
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
      const QString value = ValueOf(arguments, i, name);
      static const QRegularExpression pattern("^(\\d{2,5})[xX](\\d{2,5})$");
      const QRegularExpressionMatch match = pattern.match(value);
      const int width = match.hasMatch() ? match.captured(1).toInt() : 0;
      const int height = match.hasMatch() ? match.captured(2).toInt() : 0;
      if (width < 200 || height < 150 || width > 8192 || height > 8192)
      {
        throw InputError("--size: '" + value.toStdString() +
          "' must be WIDTHxHEIGHT in pixels, at least 200x150 (e.g. 900x700)");
      }
      options.Size = QSize(width, height);
    }
    else if (name == "--workflow")
    {
      options.Workflow = ValueOf(arguments, i, name).toLower();
      if (options.Workflow != "catcher" && options.Workflow != "topology" &&
        options.Workflow != "sketch" && options.Workflow != "inspect")
      {
        throw InputError("--workflow: '" + options.Workflow.toStdString() +
          "' is not a workflow (catcher, topology, sketch or inspect)");
      }
    }
    else if (name == "--stroke")
    {
      const QString stroke = ValueOf(arguments, i, name);
      if (stroke.isEmpty())
      {
        throw InputError("--stroke: needs a stroke JSON file");
      }
      options.Strokes << stroke;
    }
    else if (name == "--contours")
    {
      options.Contours = ValueOf(arguments, i, name);
      if (options.Contours.isEmpty())
      {
        throw InputError("--contours: needs a contour stack JSON file");
      }
    }
    else if (name == "--choose")
    {
      const QString value = ValueOf(arguments, i, name);
      bool ok = false;
      options.Choose = value.toInt(&ok);
      if (!ok || options.Choose < 0)
      {
        throw InputError("--choose: '" + value.toStdString() +
          "' must be a candidate number, 0 or more (0 is the best)");
      }
    }
    else if (name == "--script" || name == "--save-script")
    {
      const QString value = ValueOf(arguments, i, name);
      if (!value.endsWith(".json", Qt::CaseInsensitive))
      {
        throw InputError(name.toStdString() + ": '" + value.toStdString() +
          "' must name a sketch script .json file");
      }
      (name == "--script" ? options.Script : options.SaveScript) = value;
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
  if (!options.Strokes.isEmpty() && options.Workflow == "inspect")
  {
    throw InputError("--stroke: strokes are run by the catcher workflow, not --workflow inspect");
  }
  if (!options.Contours.isEmpty())
  {
    if (options.Workflow.isEmpty())
    {
      options.Workflow = "topology";
    }
    else if (options.Workflow != "topology")
    {
      throw InputError("--contours: contour stacks are enumerated by --workflow topology, not " +
        options.Workflow.toStdString());
    }
  }
  if (options.Choose >= 0 && options.Contours.isEmpty())
  {
    throw InputError("--choose: needs --contours STACK.json");
  }
  if (!options.Strokes.isEmpty() && options.Workflow == "topology")
  {
    throw InputError("--stroke: strokes are run by the catcher workflow, not --workflow topology");
  }
  for (const QString& sketch : { options.Script, options.SaveScript })
  {
    if (sketch.isEmpty())
    {
      continue;
    }
    const char* option = sketch == options.Script ? "--script" : "--save-script";
    if (options.Workflow.isEmpty())
    {
      options.Workflow = "sketch";
    }
    else if (options.Workflow != "sketch")
    {
      throw InputError(std::string(option) + ": sketch scripts belong to --workflow sketch, not " +
        options.Workflow.toStdString());
    }
  }
  if (options.Workflow == "sketch" && !options.Strokes.isEmpty())
  {
    throw InputError("--stroke: strokes are run by the catcher workflow, not --workflow sketch");
  }
  return options;
}
}
