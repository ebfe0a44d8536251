// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgKnifeSession.h
 * @brief A knife session: a closed model cut by a freeform stroke, or by the knife's gestures
 * replayed from a script, with the part to throw away chosen as the dissertation says.
 *
 * Owada, "Practical Volume Graphics", section 7.2. The freeform stroke cut sweeps the stroke
 * along the view (pvg::SweptStrokeSurface) and throws away the part on the stroke's left.
 * The knife replays the gestures of a pvg::KnifeScript:
 *  - right drag: turns the view (pvg::RotateView), the knife staying where it is;
 *  - left press on the model with no knife put: a release within ClickPixels is a click that
 *    puts the knife there (pvg::ClickFrame); holding still for HoldSeconds and dragging
 *    orients it (pvg::OrientedFrame), fixed on release; a press that misses the model does
 *    nothing;
 *  - left drag with the knife put: the blade moves along its path by the mouse's motion along
 *    the knife's y on screen (pvg::MotionAlong; motion backwards does not undo the cut);
 *  - no event for PauseSeconds while dragging, the blade inside the model: the snick; later
 *    motion deforms (+y: the part nearer the viewer, otherwise the farther one);
 *  - release: the path is finished (pvg::KnifePath) and the model cut (pvg::CutSolids). Without
 *    deformation one side is thrown away: in skin peel the peeled layer (the thinner part, on
 *    the side of the nearer bound), in normal mode the side of smaller volume; after a
 *    deformation both parts stay (the flap is turned, not removed).
 * Later gestures cut what was kept again (chained cuts, exact); a cut after a deformation is
 * refused. A script that never puts the knife on the model, or never moves it, is refused.
 */
#ifndef pvgKnifeSession_h
#define pvgKnifeSession_h

#include "PVGKnifeModule.h"
#include "pvgKnifeDeformation.h"
#include "pvgKnifePath.h"
#include "pvgKnifeScript.h"
#include "pvgSolidMesh.h"
#include "pvgStrokeGeometry.h"

#include <array>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace pvg
{
struct KnifeOptions
{
  /// A press and release closer than this (display pixels) is a click.
  double ClickPixels = 3.0;
  /// Holding the button this long (seconds) before dragging orients the knife (section 7.2:
  /// "wait a while"; the issue: "about half a second").
  double HoldSeconds = 0.5;
  /// No event for this long (seconds) while dragging is a pause: the snick.
  double PauseSeconds = 0.5;
  KnifeFrameOptions Frame;
  KnifePathOptions Path;
  KnifeDeformationOptions Deformation;
};

struct PVGKNIFE_EXPORT KnifePiece
{
  IndexedMesh Mesh; ///< caps labelled pvg::CapPatch
  bool Kept = true;
  int Side = 0;        ///< pvg::CutSide of its cut
  double Volume = 0.0; ///< of the solid (before any deformation)
  bool Closed = true;  ///< closed and manifold
  bool Deformed = false;
  /// Textured cross-sections (pvg::TextureKnifeCaps): RGB in [0, 1] per point of Mesh and per
  /// triangle; empty when the caps are not textured.
  std::vector<std::array<float, 3>> PointColours, CellColours;
  /// The exact solid the cut made (shared; reset when the piece is deformed). Mesh is it in
  /// doubles, where a cut through vertices may leave zero-area slivers that a new SolidMesh
  /// refuses: the game scores this one.
  std::shared_ptr<const SolidMesh> Solid;
};

/// The piece's exact solid if it has one, else one made from its mesh.
PVGKNIFE_EXPORT SolidMesh KnifePieceSolid(const KnifePiece& piece);

struct CutPiece; // pvgMeshCut.h

/// A piece of pvg::CutSolids as the knife reports it (kept or discarded).
PVGKNIFE_EXPORT KnifePiece ToKnifePiece(const CutPiece& piece, bool kept);

/// Milliseconds since `start`, for the stage timings of a cut.
PVGKNIFE_EXPORT double MillisecondsSince(std::chrono::steady_clock::time_point start);

/// One completed cut of the session.
struct PVGKNIFE_EXPORT KnifeCutRecord
{
  std::string Mode;        ///< "stroke", "normal" or "skin-peel"
  double R = 0.0;          ///< skin peel's layer thickness (0 for a stroke)
  double PathLength = 0.0; ///< the blade's path inside the model's image, finishing included
  bool FinishedStraight = true;
  KnifeFrame Frame;
  Polyline2 Path;         ///< the finished path, knife coordinates (y, z)
  Point2 Release{ 0, 0 }; ///< where the blade was on release (the finishing rule starts there)
  Polyline2 Swept;        ///< the path the cutting surface was swept along
  bool Deformed = false;
  double DeformationAngle = 0.0; ///< the turn of the farthest cross-section vertex (radians)
  double Kappa = 0.0;
  Vec3 AxisPoint{ 0, 0, 0 }, Axis{ 1, 0, 0 };
  double PathMs = 0.0, CutMs = 0.0, DeformationMs = 0.0;
};

struct PVGKNIFE_EXPORT KnifeOutcome
{
  double OriginalVolume = 0.0;
  std::vector<KnifePiece> Pieces; ///< kept pieces first, then discarded ones in cut order
  std::vector<KnifeCutRecord> Cuts;
  pvg::Camera Camera; ///< the view after the gestures
};

/// The freeform stroke cut: the part on the left of the stroke is thrown away.
PVGKNIFE_EXPORT KnifeOutcome StrokeKnifeCut(const SolidMesh& model, const Stroke& stroke,
                                            const std::string& strokeName = "stroke");

/// Replays a script's gestures on the model. Throws pvg::InputError (one line, naming
/// `source`) when the gestures never cut the model or a cut fails.
PVGKNIFE_EXPORT KnifeOutcome ReplayKnifeScript(const SolidMesh& model, const KnifeScript& script,
                                               const std::string& source = "script",
                                               const KnifeOptions& options = KnifeOptions());
}

#endif
