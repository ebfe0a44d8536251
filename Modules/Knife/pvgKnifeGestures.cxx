// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The knife's gesture state machine (see pvgKnifeGestures.h and pvgKnifeSession.h).
#include "pvgKnifeGestures.h"

#include "pvgError.h"
#include "pvgMeshCut.h"

#include <chrono>
#include <cmath>

namespace pvg
{
class KnifeGestures::Impl
{
public:
  using State = KnifeGestures::Phase;

  Impl(const SolidMesh& model, const Camera& camera, const std::string& source,
       const KnifeOptions& options)
    : Source(source)
    , Options(options)
    , View(camera)
  {
    this->Model.push_back(model);
    this->Result.OriginalVolume = model.Volume();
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

  KnifeOutcome Outcome() const
  {
    if (this->Result.Cuts.empty())
    {
      throw InputError(this->Source + ": " +
                       (this->Touched
                          ? "the knife was put on the model but never moved through it"
                          : "the gestures never touch the model (no left press on it)"));
    }
    KnifeOutcome outcome = this->Result;
    outcome.Pieces = this->Kept;
    outcome.Pieces.insert(outcome.Pieces.end(), this->Discarded.begin(), this->Discarded.end());
    outcome.Camera = this->View;
    return outcome;
  }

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
    this->PutMs = MillisecondsSince(start);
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
    this->Pressed = *hit;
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
      this->PutKnife(ClickFrame(this->View, this->Pressed));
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
        this->MoveMs += MillisecondsSince(start);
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
        this->PutKnife(ClickFrame(this->View, this->Pressed));
        break;
      case State::Orienting:
        this->PutKnife(this->Oriented(e.X, e.Y));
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

  KnifeFrame Oriented(double x, double y) const
  {
    return OrientedFrame(this->View, this->Pressed, x - this->PressAt[0], y - this->PressAt[1],
                         this->Options.Frame);
  }

  /// The path finished as a release finishes it, its surface, and the cut (made once).
  void CutPath()
  {
    if (this->Pending)
    {
      return;
    }
    auto pending = std::make_unique<PendingCut>();
    KnifeCutRecord& record = pending->Record;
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
    record.PathMs = this->PutMs + this->MoveMs + MillisecondsSince(pathStart);
    const auto cutStart = std::chrono::steady_clock::now();
    std::vector<const SolidMesh*> solids;
    for (const SolidMesh& solid : this->Model)
    {
      solids.push_back(&solid);
    }
    try
    {
      pending->Cut = CutSolids(solids, surface, "knife path");
    }
    catch (const InputError& error)
    {
      throw InputError(this->Source + ": " + error.what());
    }
    record.CutMs = MillisecondsSince(cutStart);
    for (const CutPiece& piece : pending->Cut.Pieces)
    {
      pending->Pieces.push_back(ToKnifePiece(piece, true));
    }
    this->Pending = std::move(pending);
  }

  /// The side that turns for the motion so far: +y the part nearer the viewer.
  int DeformedSide()
  {
    if (this->Pending->Nearer == 0)
    {
      const CameraFrame view(this->View);
      double depth[2] = { 0, 0 };
      int count[2] = { 0, 0 };
      for (const KnifePiece& piece : this->Pending->Pieces)
      {
        if (piece.Side != Uncut)
        {
          for (const Vec3& p : piece.Mesh.Points)
          {
            depth[piece.Side > 0] += view.Depth(p);
            ++count[piece.Side > 0];
          }
        }
      }
      const double mean[2] = { count[0] ? depth[0] / count[0] : 0.0,
                               count[1] ? depth[1] / count[1] : 0.0 };
      this->Pending->Nearer = mean[1] < mean[0] ? 1 : -1;
    }
    return this->Motion >= 0.0 ? this->Pending->Nearer : -this->Pending->Nearer;
  }

  /// The pieces with the flap turned by the motion so far; fills the record's deformation.
  std::vector<KnifePiece> Deformed(KnifeCutRecord* record)
  {
    const int side = this->DeformedSide();
    auto& deformations = this->Pending->Deformations[side > 0 ? 1 : 0];
    if (deformations.empty())
    {
      deformations.resize(this->Pending->Pieces.size());
      for (std::size_t i = 0; i < this->Pending->Pieces.size(); ++i)
      {
        const KnifePiece& piece = this->Pending->Pieces[i];
        if (piece.Side != side)
        {
          continue;
        }
        try
        {
          deformations[i] = std::make_shared<KnifeDeformation>(
            piece.Mesh, this->Pending->Record.Frame, this->Pending->Record.Swept, this->SnickBlade,
            side, this->Options.Deformation);
        }
        catch (const InputError&)
        {
          // A piece on that side with no cross-section behind the blade does not turn.
        }
      }
    }
    std::vector<KnifePiece> pieces = this->Pending->Pieces;
    bool any = false;
    for (std::size_t i = 0; i < pieces.size(); ++i)
    {
      if (!deformations[i])
      {
        continue;
      }
      const KnifeDeformation& deformation = *deformations[i];
      const double kappa = deformation.KappaForMotion(this->Motion);
      if (record)
      {
        record->Kappa = kappa;
        record->DeformationAngle = kappa * deformation.Reach();
        record->AxisPoint = deformation.AxisPoint();
        record->Axis = deformation.Axis();
      }
      pieces[i].Mesh = deformation.Apply(kappa);
      pieces[i].Deformed = true;
      pieces[i].Solid.reset(); // no longer the solid the cut made
      any = true;
    }
    if (!any)
    {
      throw InputError(this->Source +
                       ": the snick made no flap to turn (no cross-section behind the blade)");
    }
    return pieces;
  }

  /// Release: finish the path, cut, and deform or throw a part away.
  void Complete(bool deformed)
  {
    this->CutPath(); // made at the snick already when the flap was previewed
    KnifeCutRecord record = this->Pending->Record;
    std::vector<KnifePiece> keptPieces;
    if (deformed)
    {
      const auto deformStart = std::chrono::steady_clock::now();
      keptPieces = this->Deformed(&record);
      record.Deformed = true;
      record.DeformationMs = MillisecondsSince(deformStart);
      this->DeformedAlready = true;
    }
    else
    {
      const KnifePath& path = *this->Path;
      int discard = NegativeSide;
      if (path.Mode() == KnifeMode::SkinPeel)
      {
        discard = path.PeelSide(); // the peeled layer: the thinner part
      }
      else
      {
        double volume[2] = { 0, 0 };
        for (const CutPiece& piece : this->Pending->Cut.Pieces)
        {
          if (piece.Side != Uncut)
          {
            volume[piece.Side > 0] += piece.Volume;
          }
        }
        discard = volume[1] < volume[0] ? PositiveSide : NegativeSide;
      }
      std::vector<SolidMesh> kept;
      for (std::size_t i = 0; i < this->Pending->Cut.Pieces.size(); ++i)
      {
        const CutPiece& piece = this->Pending->Cut.Pieces[i];
        KnifePiece out = std::move(this->Pending->Pieces[i]);
        if (piece.Side != discard)
        {
          kept.push_back(piece.Solid);
          keptPieces.push_back(std::move(out));
        }
        else
        {
          out.Kept = false;
          this->Discarded.push_back(std::move(out));
        }
      }
      this->Model = std::move(kept);
      this->Refresh();
    }
    this->Kept = std::move(keptPieces);
    this->Result.Cuts.push_back(std::move(record));
    this->Pending.reset();
    this->Path.reset();
    this->PutMs = this->MoveMs = 0.0;
    this->Now = State::Idle;
  }

  struct PendingCut
  {
    KnifeCutRecord Record;
    CutResult Cut;
    std::vector<KnifePiece> Pieces;
    int Nearer = 0;
    std::vector<std::shared_ptr<KnifeDeformation>> Deformations[2];
  };

  std::string Source;
  KnifeOptions Options;
  Camera View;
  std::vector<SolidMesh> Model;
  IndexedMesh Mesh;
  KnifeOutcome Result;
  std::vector<KnifePiece> Kept, Discarded;
  State Now = State::Idle;
  bool RightDown = false, Touched = false, DeformedAlready = false;
  Point2 LastRight{ 0, 0 }, PressAt{ 0, 0 }, Last{ 0, 0 }, SnickBlade{ 0, 0 };
  double PressT = 0.0, LastT = 0.0, Advance = 0.0, Motion = 0.0, PutMs = 0.0, MoveMs = 0.0;
  Vec3 Pressed{ 0, 0, 0 };
  std::unique_ptr<KnifePath> Path;
  std::unique_ptr<PendingCut> Pending;
};

KnifeGestures::KnifeGestures(const SolidMesh& model, const Camera& camera,
                             const std::string& source, const KnifeOptions& options)
  : State(std::make_unique<Impl>(model, camera, source, options))
{
}

KnifeGestures::~KnifeGestures() = default;

void KnifeGestures::Handle(const KnifeEvent& event)
{
  this->State->Handle(event);
}

KnifeOutcome KnifeGestures::Outcome() const
{
  return this->State->Outcome();
}

KnifeGestures::Phase KnifeGestures::Now() const
{
  return this->State->Now;
}

const Camera& KnifeGestures::View() const
{
  return this->State->View;
}

const KnifePath* KnifeGestures::Path() const
{
  return this->State->Path.get();
}

const Vec3& KnifeGestures::PressPoint() const
{
  return this->State->Pressed;
}

KnifeFrame KnifeGestures::OrientingFrame(double x, double y) const
{
  return this->State->Oriented(x, y);
}

const IndexedMesh& KnifeGestures::ModelMesh() const
{
  return this->State->Mesh;
}

std::size_t KnifeGestures::NumberOfCuts() const
{
  return this->State->Result.Cuts.size();
}

std::vector<KnifePiece> KnifeGestures::DeformationPreview()
{
  if (this->State->Now != Phase::Deforming)
  {
    return {};
  }
  this->State->CutPath();
  return this->State->Deformed(nullptr);
}
}
