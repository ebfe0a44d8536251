// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Knife sessions: the stroke cut and the replay of knife gestures (see pvgKnifeSession.h).
#include "pvgKnifeSession.h"

#include "pvgKnifeGestures.h"

#include "pvgError.h"
#include "pvgMeshCut.h"
#include "pvgStrokeCutSurface.h"

#include <chrono>
#include <cmath>

namespace pvg
{
namespace
{
void JoinBounds(const SolidMesh& solid, double bounds[6], bool first)
{
  const auto b = solid.Bounds();
  for (int k = 0; k < 3; ++k)
  {
    bounds[2 * k] = first ? b[2 * k] : std::min(bounds[2 * k], b[2 * k]);
    bounds[2 * k + 1] = first ? b[2 * k + 1] : std::max(bounds[2 * k + 1], b[2 * k + 1]);
  }
}
}

KnifePiece ToKnifePiece(const CutPiece& piece, bool kept)
{
  KnifePiece out;
  out.Mesh = piece.Solid.ToIndexedMesh();
  out.Kept = kept;
  out.Side = piece.Side;
  out.Volume = piece.Volume;
  out.Closed = piece.Solid.IsClosedManifold();
  out.Solid = std::make_shared<const SolidMesh>(piece.Solid);
  return out;
}

SolidMesh KnifePieceSolid(const KnifePiece& piece)
{
  return piece.Solid ? *piece.Solid : SolidMesh::FromIndexedMesh(piece.Mesh, "a kept piece");
}

double MillisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}

KnifeOutcome StrokeKnifeCut(const SolidMesh& model, const Stroke& stroke,
                            const std::string& strokeName)
{
  KnifeOutcome outcome;
  outcome.OriginalVolume = model.Volume();
  outcome.Camera = stroke.Camera;
  double bounds[6];
  JoinBounds(model, bounds, true);
  KnifeCutRecord record;
  record.Mode = "stroke";
  const auto pathStart = std::chrono::steady_clock::now();
  const IndexedMesh surface = SweptStrokeSurface(stroke, bounds);
  record.PathMs = MillisecondsSince(pathStart);
  const auto cutStart = std::chrono::steady_clock::now();
  const CutResult cut = CutSolids({ &model }, surface, strokeName);
  record.CutMs = MillisecondsSince(cutStart);
  record.PathLength = PolylineLength(stroke.Points, stroke.IsClosed()) *
    CameraFrame(stroke.Camera)
      .WorldPerPixel(CameraFrame(stroke.Camera)
                       .Depth({ 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
                                0.5 * (bounds[4] + bounds[5]) }));
  // The part on the left of the stroke is thrown away (section 7.2, after Teddy).
  for (const CutPiece& piece : cut.Pieces)
  {
    if (piece.Side != NegativeSide)
    {
      outcome.Pieces.push_back(ToKnifePiece(piece, true));
    }
  }
  for (const CutPiece& piece : cut.Pieces)
  {
    if (piece.Side == NegativeSide)
    {
      outcome.Pieces.push_back(ToKnifePiece(piece, false));
    }
  }
  outcome.Cuts.push_back(record);
  return outcome;
}

KnifeOutcome ReplayKnifeScript(const SolidMesh& model, const KnifeScript& script,
                               const std::string& source, const KnifeOptions& options)
{
  KnifeGestures replay(model, script.Camera, source, options);
  for (const KnifeEvent& event : script.Events)
  {
    replay.Handle(event);
  }
  return replay.Outcome();
}
}
