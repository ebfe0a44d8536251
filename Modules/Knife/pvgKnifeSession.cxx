// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Knife sessions: the stroke cut and the replay of knife gestures (see pvgKnifeSession.h).
#include "pvgKnifeSession.h"

#include "pvgError.h"
#include "pvgMeshCut.h"
#include "pvgStrokeCutSurface.h"

#include <chrono>
#include <cmath>
#include <memory>

namespace pvg
{
namespace
{
double Since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}

KnifePiece MakePiece(const CutPiece& piece, bool kept)
{
  KnifePiece out;
  out.Mesh = piece.Solid.ToIndexedMesh();
  out.Kept = kept;
  out.Side = piece.Side;
  out.Volume = piece.Volume;
  out.Closed = piece.Solid.IsClosedManifold();
  return out;
}

void JoinBounds(const SolidMesh& solid, double bounds[6], bool first)
{
  const auto b = solid.Bounds();
  for (int k = 0; k < 3; ++k)
  {
    bounds[2 * k] = first ? b[2 * k] : std::min(bounds[2 * k], b[2 * k]);
    bounds[2 * k + 1] = first ? b[2 * k + 1] : std::max(bounds[2 * k + 1], b[2 * k + 1]);
  }
}

/// The gesture state machine of pvgKnifeSession.h.
class Replay
{
public:
  Replay(const SolidMesh& model, const KnifeScript& script, const std::string& source,
         const KnifeOptions& options)
    : Source(source)
    , Options(options)
    , View(script.Camera)
  {
    this->Model.push_back(model);
    this->Outcome.OriginalVolume = model.Volume();
    this->Refresh();
  }

  void Handle(const KnifeEvent& e)
  {
    if (e.Button == KnifeButton::Right)
    {
      this->RightDown = e.Type == KnifeEventType::Press;
      this->LastRight = { e.X, e.Y };
      return;
    }
    if (e.Type == KnifeEventType::Move)
    {
      this->Move(e);
    }
    else if (e.Type == KnifeEventType::Press)
    {
      this->Press(e);
    }
    else
    {
      this->Release(e);
    }
  }

  KnifeOutcome Finish()
  {
    if (this->Outcome.Cuts.empty())
    {
      throw InputError(this->Source + ": " +
                       (this->Touched
                          ? "the knife was put on the model but never moved through it"
                          : "the gestures never touch the model (no left press on it)"));
    }
    std::vector<KnifePiece> pieces = std::move(this->Kept);
    for (KnifePiece& piece : this->Discarded)
    {
      pieces.push_back(std::move(piece));
    }
    this->Outcome.Pieces = std::move(pieces);
    this->Outcome.Camera = this->View;
    return std::move(this->Outcome);
  }

private:
  enum class State
  {
    Idle,
    Missed,    ///< the press missed the model: nothing until release
    Pressed,   ///< on the model, not moved yet
    Orienting, ///< held, then dragged: the knife turns
    Put,       ///< the knife lies on the model
    Moving,    ///< the blade moves
    Deforming  ///< after the snick
  };

  /// The kept solids as one mesh, for picking and for the knife image.
  void Refresh()
  {
    this->Mesh = IndexedMesh();
    for (const SolidMesh& solid : this->Model)
    {
      const IndexedMesh m = solid.ToIndexedMesh();
      const int offset = static_cast<int>(this->Mesh.Points.size());
      this->Mesh.Points.insert(this->Mesh.Points.end(), m.Points.begin(), m.Points.end());
      for (auto t : m.Triangles)
      {
        this->Mesh.Triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
      }
    }
  }

  Vec3 BladePoint() const
  {
    const Point2 b = this->Path->Traced().back();
    return this->Path->Frame().ToWorld(0.0, b[0], b[1]);
  }

  void PutKnife(const KnifeFrame& frame)
  {
    const auto start = std::chrono::steady_clock::now();
    this->Path = std::make_unique<KnifePath>(this->Mesh, frame, this->Options.Path);
    this->PutMs = Since(start);
    this->Advance = 0.0;
    this->Now = State::Put;
  }

  void Press(const KnifeEvent& e)
  {
    if (this->Now == State::Put)
    {
      this->Now = State::Moving;
      this->Last = { e.X, e.Y };
      this->LastT = e.T;
      return;
    }
    if (this->Now != State::Idle)
    {
      return;
    }
    if (this->DeformedAlready)
    {
      throw InputError(this->Source + ": a cut after a deformation is not supported");
    }
    const auto hit = PickMesh(this->Mesh, this->View, e.X, e.Y);
    if (!hit)
    {
      this->Now = State::Missed;
      return;
    }
    this->Touched = true;
    this->PressPoint = *hit;
    this->PressAt = { e.X, e.Y };
    this->PressT = e.T;
    this->Now = State::Pressed;
  }

  void Move(const KnifeEvent& e)
  {
    if (this->RightDown)
    {
      this->View = RotateView(this->View, e.X - this->LastRight[0], e.Y - this->LastRight[1]);
      this->LastRight = { e.X, e.Y };
      return;
    }
    if (this->Now == State::Pressed &&
        std::hypot(e.X - this->PressAt[0], e.Y - this->PressAt[1]) > this->Options.ClickPixels)
    {
      if (e.T - this->PressT >= this->Options.HoldSeconds)
      {
        this->Now = State::Orienting;
        return;
      }
      // Dragged at once: the knife is put as by a click, and this drag moves it.
      this->PutKnife(ClickFrame(this->View, this->PressPoint));
      this->Now = State::Moving;
      this->Last = this->PressAt;
      this->LastT = this->PressT;
    }
    if (this->Now == State::Moving)
    {
      const Point2 b = this->Path->Traced().back();
      if (e.T - this->LastT >= this->Options.PauseSeconds && this->Path->Travelled() > 0.0 &&
          this->Path->Image().InForeground(b[0], b[1]))
      {
        this->Now = State::Deforming; // the snick (section 7.2, "Deformation")
        this->SnickBlade = b;
        this->Motion = 0.0;
      }
      else
      {
        const auto start = std::chrono::steady_clock::now();
        this->Advance += MotionAlong(this->View, this->BladePoint(), this->Path->Frame().Y,
                                     e.X - this->Last[0], e.Y - this->Last[1]);
        this->Path->AdvanceTo(this->Advance);
        this->MoveMs += Since(start);
      }
    }
    if (this->Now == State::Deforming)
    {
      this->Motion += MotionAlong(this->View, this->BladePoint(), this->Path->Frame().Y,
                                  e.X - this->Last[0], e.Y - this->Last[1]);
    }
    this->Last = { e.X, e.Y };
    this->LastT = e.T;
  }

  void Release(const KnifeEvent& e)
  {
    switch (this->Now)
    {
      case State::Pressed:
        this->PutKnife(ClickFrame(this->View, this->PressPoint));
        break;
      case State::Orienting:
        this->PutKnife(OrientedFrame(this->View, this->PressPoint, e.X - this->PressAt[0],
                                     e.Y - this->PressAt[1], this->Options.Frame));
        break;
      case State::Moving:
        this->Move(KnifeEvent{ e.T, KnifeEventType::Move, KnifeButton::None, e.X, e.Y });
        if (this->Now == State::Deforming)
        {
          this->Complete(true);
        }
        else if (this->Path->Travelled() > 0.0)
        {
          this->Complete(false);
        }
        else
        {
          this->Now = State::Put; // not moved: the knife stays put
        }
        break;
      case State::Deforming:
        this->Move(KnifeEvent{ e.T, KnifeEventType::Move, KnifeButton::None, e.X, e.Y });
        this->Complete(true);
        break;
      case State::Missed:
        this->Now = State::Idle;
        break;
      default:
        break;
    }
  }

  /// Release: finish the path, cut, and deform or throw a part away.
  void Complete(bool deformed)
  {
    KnifeCutRecord record;
    const auto pathStart = std::chrono::steady_clock::now();
    const KnifePath& path = *this->Path;
    record.Mode = KnifeModeName(path.Mode());
    record.R = path.Radius();
    record.Frame = path.Frame();
    record.Release = path.Traced().back();
    record.Path = path.Finished(&record.FinishedStraight);
    const IndexedMesh surface = path.CuttingSurface(record.Path, &record.Swept);
    for (std::size_t k = 1; k < record.Path.size(); ++k)
    {
      const Point2& a = record.Path[k - 1];
      const Point2& b = record.Path[k];
      if (path.Image().InForeground(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])))
      {
        record.PathLength += std::hypot(b[0] - a[0], b[1] - a[1]);
      }
    }
    record.PathMs = this->PutMs + this->MoveMs + Since(pathStart);

    const auto cutStart = std::chrono::steady_clock::now();
    std::vector<const SolidMesh*> solids;
    for (const SolidMesh& solid : this->Model)
    {
      solids.push_back(&solid);
    }
    CutResult cut;
    try
    {
      cut = CutSolids(solids, surface, "knife path");
    }
    catch (const InputError& error)
    {
      throw InputError(this->Source + ": " + error.what());
    }
    record.CutMs = Since(cutStart);

    std::vector<SolidMesh> kept;
    std::vector<KnifePiece> keptPieces;
    if (deformed)
    {
      const auto deformStart = std::chrono::steady_clock::now();
      // +y deforms the part nearer the viewer, otherwise the farther one.
      const CameraFrame view(this->View);
      double depth[2] = { 0, 0 };
      int count[2] = { 0, 0 };
      for (const CutPiece& piece : cut.Pieces)
      {
        if (piece.Side != Uncut)
        {
          const IndexedMesh m = piece.Solid.ToIndexedMesh();
          for (const Vec3& p : m.Points)
          {
            depth[piece.Side > 0] += view.Depth(p);
            ++count[piece.Side > 0];
          }
        }
      }
      const double mean[2] = { count[0] ? depth[0] / count[0] : 0.0,
                               count[1] ? depth[1] / count[1] : 0.0 };
      const int nearer = mean[1] < mean[0] ? 1 : -1;
      const int side = this->Motion >= 0.0 ? nearer : -nearer;
      bool any = false;
      for (const CutPiece& piece : cut.Pieces)
      {
        KnifePiece out = MakePiece(piece, true);
        if (piece.Side == side)
        {
          try
          {
            const KnifeDeformation deformation(out.Mesh, record.Frame, record.Swept,
                                               this->SnickBlade, side, this->Options.Deformation);
            record.Kappa = deformation.KappaForMotion(this->Motion);
            record.DeformationAngle = record.Kappa * deformation.Reach();
            record.AxisPoint = deformation.AxisPoint();
            record.Axis = deformation.Axis();
            out.Mesh = deformation.Apply(record.Kappa);
            out.Deformed = true;
            any = true;
          }
          catch (const InputError&)
          {
            // A piece on that side with no cross-section behind the blade does not turn.
          }
        }
        keptPieces.push_back(std::move(out));
      }
      if (!any)
      {
        throw InputError(this->Source +
                         ": the snick made no flap to turn (no cross-section "
                         "behind the blade)");
      }
      record.Deformed = true;
      record.DeformationMs = Since(deformStart);
      this->DeformedAlready = true;
    }
    else
    {
      int discard = NegativeSide;
      if (path.Mode() == KnifeMode::SkinPeel)
      {
        discard = path.PeelSide(); // the peeled layer: the thinner part
      }
      else
      {
        double volume[2] = { 0, 0 };
        for (const CutPiece& piece : cut.Pieces)
        {
          if (piece.Side != Uncut)
          {
            volume[piece.Side > 0] += piece.Volume;
          }
        }
        discard = volume[1] < volume[0] ? PositiveSide : NegativeSide;
      }
      for (const CutPiece& piece : cut.Pieces)
      {
        const bool keep = piece.Side != discard;
        if (keep)
        {
          kept.push_back(piece.Solid);
          keptPieces.push_back(MakePiece(piece, true));
        }
        else
        {
          this->Discarded.push_back(MakePiece(piece, false));
        }
      }
      this->Model = std::move(kept);
      this->Refresh();
    }
    this->Kept = std::move(keptPieces);
    this->Outcome.Cuts.push_back(std::move(record));
    this->Path.reset();
    this->PutMs = this->MoveMs = 0.0;
    this->Now = State::Idle;
  }

  std::string Source;
  KnifeOptions Options;
  Camera View;
  std::vector<SolidMesh> Model;
  IndexedMesh Mesh;
  KnifeOutcome Outcome;
  std::vector<KnifePiece> Kept, Discarded;
  State Now = State::Idle;
  bool RightDown = false, Touched = false, DeformedAlready = false;
  Point2 LastRight{ 0, 0 }, PressAt{ 0, 0 }, Last{ 0, 0 }, SnickBlade{ 0, 0 };
  double PressT = 0.0, LastT = 0.0, Advance = 0.0, Motion = 0.0, PutMs = 0.0, MoveMs = 0.0;
  Vec3 PressPoint{ 0, 0, 0 };
  std::unique_ptr<KnifePath> Path;
};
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
  record.PathMs = Since(pathStart);
  const auto cutStart = std::chrono::steady_clock::now();
  const CutResult cut = CutSolids({ &model }, surface, strokeName);
  record.CutMs = Since(cutStart);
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
      outcome.Pieces.push_back(MakePiece(piece, true));
    }
  }
  for (const CutPiece& piece : cut.Pieces)
  {
    if (piece.Side == NegativeSide)
    {
      outcome.Pieces.push_back(MakePiece(piece, false));
    }
  }
  outcome.Cuts.push_back(record);
  return outcome;
}

KnifeOutcome ReplayKnifeScript(const SolidMesh& model, const KnifeScript& script,
                               const std::string& source, const KnifeOptions& options)
{
  Replay replay(model, script, source, options);
  for (const KnifeEvent& event : script.Events)
  {
    replay.Handle(event);
  }
  return replay.Finish();
}
}
