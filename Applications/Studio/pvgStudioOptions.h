/**
 * @file pvgStudioOptions.h
 * @brief The command line of pvg-studio.
 *
 *   pvg-studio [FILE] [--preset NAME|FILE] [--view left|right|anterior|posterior|superior|inferior]
 *              [--workflow catcher|topology|sketch|inspect] [--stroke STROKE.json]...
 *              [--script SKETCH.json] [--save-script OUT.json]
 *              [--contours STACK.json [--choose I]] [--size WxH] [--screenshot OUT.png]
 */
#ifndef pvgStudioOptions_h
#define pvgStudioOptions_h

#include <QSize>
#include <QString>
#include <QStringList>

namespace pvg
{
struct StudioOptions
{
  QString File;       ///< "" opens the default head
  QString Preset;     ///< "" lets the volume choose
  QString View = "left";
  QSize Size{ 1100, 800 }; ///< of the whole window
  QString Screenshot; ///< "" runs interactively
  QString Workflow;   ///< "catcher", "topology", "sketch", "inspect", or "" (catcher for volumes, inspect for meshes)
  QStringList Strokes; ///< stroke JSON files replayed in the catcher, in order (later ones add)
  QString Contours;   ///< a contour stack JSON enumerated in the topology workflow ("": none)
  int Choose = -1;    ///< the topology candidate shown (-1: the best)
  QString Script;     ///< a sketch script replayed in the sketch workflow ("": none)
  QString SaveScript; ///< where the sketch workflow writes its recorded script ("": nowhere)
  bool Help = false;
};

/// The usage text printed by --help.
QString StudioUsage();

/// Parses arguments (argv[0] first, as QCoreApplication::arguments gives them). Throws
/// pvg::InputError with one line naming the option and the problem.
StudioOptions ParseStudioOptions(const QStringList& arguments);
}

#endif
