// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The volume catcher on real data: the ITK example head, with a stroke made from the
// projected outline of its skull-stripped brain, as the acceptance asks; the iron
// protein; an RGB volume; and bad input.
#include "pvgAnatomicalView.h"
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgOutlineStroke.h"
#include "pvgTransferFunctionPresetFile.h"
#include "pvgVolumeIO.h"
#include "vtkPVGStroke.h"
#include "vtkPVGTransferFunctionPreset.h"
#include "vtkPVGVolumeCatcher.h"

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkImageConnectivityFilter.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <thread>

namespace
{
struct Head
{
  vtkSmartPointer<vtkImageData> T1;
  vtkSmartPointer<vtkImageData> Brain;
};

// The head and its brain (labels 4, 5, 6 of the skull strip; non-zero is brain), or empty.
Head LoadHead()
{
  const std::string t1 = pvg::FindDataFile("KmeansTest_T1UCharRaw.nii.gz");
  const std::string brain = pvg::FindDataFile("KmeansTest_T1RawSkullStrip.nii.gz");
  if (t1.empty() || brain.empty())
  {
    return {};
  }
  return { pvg::ReadVolume(t1), pvg::ReadVolume(brain) };
}

// Catches the brain with the filter's default Q, or with `q` when it is given (0: per stroke).
double CatchBrain(const Head& head, const std::string& view, unsigned seed, bool clockwise,
                  double q = -1.0)
{
  double bounds[6];
  head.T1->GetBounds(bounds);
  const pvg::Camera camera = pvg::AnatomicalCamera(pvg::ParseAnatomicalView(view), bounds,
                                                   pvg::PatientDirection(head.T1), 800, 600);
  vtkNew<vtkPVGStroke> stroke;
  stroke->SetStroke(pvg::testing::OutlineStroke(head.Brain, camera, 3.0, seed, clockwise));
  vtkNew<vtkPVGTransferFunctionPreset> preset;
  EXPECT_TRUE(preset->Load("mri-head"));
  vtkNew<vtkPVGVolumeCatcher> catcher;
  catcher->SetInputData(head.T1);
  catcher->SetStroke(stroke);
  catcher->SetPreset(preset);
  if (q >= 0.0)
  {
    catcher->SetQ(q);
  }
  catcher->Update();
  EXPECT_STREQ(catcher->GetErrorMessage(), "");
  const double dice = pvg::testing::Dice(catcher->GetMask(), head.Brain);
  std::cout << view << (clockwise ? " clockwise" : " counter-clockwise") << ": Dice " << dice
            << " at Q " << catcher->GetQUsed() << ", " << catcher->GetVoxelCount() << " voxels, "
            << catcher->GetTimingsJSON() << "\n";
  return dice;
}
}

TEST(VolumeCatcher, CatchesTheBrainFromTheLeft)
{
  const Head head = LoadHead();
  if (!head.T1)
  {
    GTEST_SKIP() << "insighttoolkit5-examples head data not installed";
  }
  EXPECT_GE(CatchBrain(head, "left", 1, true), 0.85);
}

TEST(VolumeCatcher, OneThreadAndAllThreadsCatchTheSameVoxels)
{
  // The per-voxel passes, the pair list, the flattening of SRM's regions, the closing and the
  // peel run in parallel; SRM's merge order is the serial one. The result must not depend on
  // the number of threads: the same mask, voxel for voxel, and the same surface.
  const Head head = LoadHead();
  if (!head.T1)
  {
    GTEST_SKIP() << "insighttoolkit5-examples head data not installed";
  }
  double bounds[6];
  head.T1->GetBounds(bounds);
  const pvg::Camera camera = pvg::AnatomicalCamera(pvg::AnatomicalView::Anterior, bounds,
                                                   pvg::PatientDirection(head.T1), 800, 600);
  vtkNew<vtkPVGStroke> stroke;
  stroke->SetStroke(pvg::testing::OutlineStroke(head.Brain, camera, 3.0, 4, true));
  vtkNew<vtkPVGTransferFunctionPreset> preset;
  ASSERT_TRUE(preset->Load("mri-head"));
  auto catchWith = [&](int threads) {
    vtkSMPTools::Initialize(threads);
    vtkNew<vtkPVGVolumeCatcher> catcher;
    catcher->SetInputData(head.T1);
    catcher->SetStroke(stroke);
    catcher->SetPreset(preset);
    catcher->Update();
    EXPECT_STREQ(catcher->GetErrorMessage(), "");
    auto* labels =
      vtkUnsignedCharArray::SafeDownCast(catcher->GetMask()->GetPointData()->GetScalars());
    std::vector<unsigned char> mask;
    if (labels)
    {
      mask.assign(labels->GetPointer(0), labels->GetPointer(0) + labels->GetNumberOfValues());
    }
    return std::make_pair(mask, catcher->GetSurface()->GetNumberOfPoints());
  };
  const auto serial = catchWith(1);
  const auto parallel =
    catchWith(static_cast<int>(std::max(2u, std::thread::hardware_concurrency())));
  vtkSMPTools::Initialize(0); // back to the default for the tests that follow
  ASSERT_FALSE(serial.first.empty());
  EXPECT_GT(std::count(serial.first.begin(), serial.first.end(), 1), 50000);
  EXPECT_TRUE(serial.first == parallel.first) << "the mask depends on the thread count";
  EXPECT_EQ(serial.second, parallel.second);
}

TEST(VolumeCatcher, CatchesTheBrainFromAbove)
{
  const Head head = LoadHead();
  if (!head.T1)
  {
    GTEST_SKIP() << "insighttoolkit5-examples head data not installed";
  }
  EXPECT_GE(CatchBrain(head, "superior", 2, true), 0.85);
}

TEST(VolumeCatcher, ChoosingQPerStrokeAlsoCatchesTheBrain)
{
  const Head head = LoadHead();
  if (!head.T1)
  {
    GTEST_SKIP() << "insighttoolkit5-examples head data not installed";
  }
  EXPECT_GE(CatchBrain(head, "anterior", 4, true, 0.0), 0.85);
}

TEST(VolumeCatcher, AnOpenStrokeAlongPartOfTheOutlineCatchesTheBrain)
{
  // Three quarters of the outline, drawn clockwise: the inside is on the right. The band of
  // background seeds on its left keeps the air out (without it Dice is 0.22 from the left).
  const Head head = LoadHead();
  if (!head.T1)
  {
    GTEST_SKIP() << "insighttoolkit5-examples head data not installed";
  }
  double bounds[6];
  head.T1->GetBounds(bounds);
  const pvg::Camera camera = pvg::AnatomicalCamera(pvg::AnatomicalView::Left, bounds,
                                                   pvg::PatientDirection(head.T1), 800, 600);
  pvg::Stroke open = pvg::testing::OutlineStroke(head.Brain, camera, 3.0, 1, true);
  open.Points.resize(open.Points.size() * 3 / 4);
  open.Closed = false;
  vtkNew<vtkPVGStroke> stroke;
  stroke->SetStroke(open);
  vtkNew<vtkPVGTransferFunctionPreset> preset;
  ASSERT_TRUE(preset->Load("mri-head"));
  vtkNew<vtkPVGVolumeCatcher> catcher;
  catcher->SetInputData(head.T1);
  catcher->SetStroke(stroke);
  catcher->SetPreset(preset);
  catcher->Update();
  ASSERT_STREQ(catcher->GetErrorMessage(), "");
  const double dice = pvg::testing::Dice(catcher->GetMask(), head.Brain);
  std::cout << "open stroke from the left: Dice " << dice << "\n";
  EXPECT_GE(dice, 0.8);
}

TEST(VolumeCatcher, CounterClockwiseStrokesWorkToo)
{
  const Head head = LoadHead();
  if (!head.T1)
  {
    GTEST_SKIP() << "insighttoolkit5-examples head data not installed";
  }
  EXPECT_GE(CatchBrain(head, "left", 3, false), 0.85);
}

namespace
{
// The two large lobes of the iron protein at iso-value 120 (at 100 they interleave), as masks
// (largest first).
std::pair<vtkSmartPointer<vtkImageData>, vtkSmartPointer<vtkImageData>> Lobes(vtkImageData* protein)
{
  vtkNew<vtkImageConnectivityFilter> components;
  components->SetInputData(protein);
  components->SetScalarRange(120, 255);
  components->SetExtractionModeToAllRegions();
  components->SetLabelModeToSizeRank();
  components->Update();
  auto lobe = [&](int rank) {
    auto mask = vtkSmartPointer<vtkImageData>::New();
    mask->DeepCopy(components->GetOutput());
    vtkDataArray* labels = mask->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < labels->GetNumberOfTuples(); ++i)
    {
      labels->SetTuple1(i, labels->GetTuple1(i) == rank ? 1 : 0);
    }
    return mask;
  };
  return { lobe(1), lobe(2) };
}

std::size_t Count(vtkImageData* a, vtkImageData* b = nullptr)
{
  vtkDataArray* x = a->GetPointData()->GetScalars();
  vtkDataArray* y = b ? b->GetPointData()->GetScalars() : nullptr;
  std::size_t n = 0;
  for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i)
  {
    n += x->GetTuple1(i) != 0 && (!y || y->GetTuple1(i) != 0);
  }
  return n;
}

// Whether the screen boxes of two masks' projections are apart.
bool ProjectionsApart(vtkImageData* a, vtkImageData* b, const pvg::Camera& camera)
{
  const pvg::CameraFrame frame(camera);
  auto box = [&](vtkImageData* m) {
    std::array<double, 4> r{ 1e9, -1e9, 1e9, -1e9 };
    vtkDataArray* v = m->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < v->GetNumberOfTuples(); ++i)
    {
      if (v->GetTuple1(i) != 0)
      {
        double p[3];
        m->GetPoint(i, p);
        const auto d = frame.Project({ p[0], p[1], p[2] });
        r = { std::min(r[0], d[0]), std::max(r[1], d[0]), std::min(r[2], d[1]),
              std::max(r[3], d[1]) };
      }
    }
    return r;
  };
  const auto ra = box(a), rb = box(b);
  return ra[1] + 25 < rb[0] || rb[1] + 25 < ra[0] || ra[3] + 25 < rb[2] || rb[3] + 25 < ra[2];
}
}

TEST(VolumeCatcher, SelectsOneLobeOfTheIronProtein)
{
  const std::string path = pvg::FindDataFile("neghip.slc");
  if (path.empty())
  {
    GTEST_SKIP() << "../shared/data/neghip.slc not found";
  }
  auto protein = pvg::ReadVolume(path);
  const auto [lobe, neighbour] = Lobes(protein);
  double bounds[6];
  protein->GetBounds(bounds);
  // Look from directions around the protein (azimuth steps about z, then elevation) until
  // the two lobes are apart on screen.
  for (int step = 0; step < 36; ++step)
  {
    pvg::Camera camera = pvg::AnatomicalCamera(pvg::AnatomicalView::Left, bounds,
                                               pvg::PatientDirection(protein), 600, 600);
    vtkNew<vtkCamera> turn;
    pvg::ApplyCamera(camera, turn);
    turn->Azimuth(30.0 * (step % 12));
    turn->Elevation(30.0 * (step / 12));
    turn->OrthogonalizeViewUp();
    camera = pvg::CameraFromVTK(turn, 600, 600);
    const std::string view = "azimuth " + std::to_string(30 * (step % 12)) + ", elevation " +
      std::to_string(30 * (step / 12));
    if (!ProjectionsApart(lobe, neighbour, camera))
    {
      continue; // from here one lobe hides behind the other
    }
    vtkNew<vtkPVGStroke> stroke;
    stroke->SetStroke(pvg::testing::OutlineStroke(lobe, camera, 3.0, 5));
    vtkNew<vtkPVGTransferFunctionPreset> preset;
    ASSERT_TRUE(preset->Load("grey-ramp"));
    vtkNew<vtkPVGVolumeCatcher> catcher;
    catcher->SetInputData(protein);
    catcher->SetStroke(stroke);
    catcher->SetPreset(preset);
    catcher->Update();
    ASSERT_STREQ(catcher->GetErrorMessage(), "");
    vtkImageData* mask = catcher->GetMask();
    const double recall = double(Count(mask, lobe)) / Count(lobe);
    const double intoNeighbour = double(Count(mask, neighbour)) / Count(neighbour);
    std::cout << view << ": lobe " << Count(lobe) << " voxels, caught " << Count(mask)
              << ", recall " << recall << ", into the neighbour " << intoNeighbour << "\n";
    EXPECT_GE(recall, 0.8) << "from the " << view;
    EXPECT_LE(intoNeighbour, 0.01) << "from the " << view;
    EXPECT_LE(Count(mask), 4 * Count(lobe)) << "the lobe and its halo, not the whole protein";
    return;
  }
  FAIL() << "no view shows the two lobes apart";
}

TEST(VolumeCatcher, RunsOnAnRGBVolume)
{
  const std::string path = pvg::FindDataFile("ct_perfusion.nii.gz");
  if (path.empty())
  {
    GTEST_SKIP() << "../shared/data/ct_perfusion.nii.gz not found";
  }
  auto rgb = pvg::ReadVolume(path);
  ASSERT_EQ(rgb->GetNumberOfScalarComponents(), 3);
  double bounds[6];
  rgb->GetBounds(bounds);
  const pvg::Camera camera = pvg::AnatomicalCamera(pvg::AnatomicalView::Superior, bounds,
                                                   pvg::PatientDirection(rgb), 600, 600);
  pvg::Stroke circle;
  circle.Camera = camera;
  for (int k = 0; k < 120; ++k)
  {
    const double a = -2 * 3.14159265358979 * k / 120;
    circle.Points.push_back({ 300 + 90 * std::cos(a), 300 + 90 * std::sin(a) });
  }
  vtkNew<vtkPVGStroke> stroke;
  stroke->SetStroke(circle);
  vtkNew<vtkPVGTransferFunctionPreset> preset;
  ASSERT_TRUE(preset->Load("rgb-colour"));
  vtkNew<vtkPVGVolumeCatcher> catcher;
  catcher->SetInputData(rgb);
  catcher->SetStroke(stroke);
  catcher->SetPreset(preset);
  catcher->Update();
  ASSERT_STREQ(catcher->GetErrorMessage(), "");
  EXPECT_GT(catcher->GetVoxelCount(), 0);
  EXPECT_GT(catcher->GetSurface()->GetNumberOfPolys(), 0);
  EXPECT_GT(catcher->GetNumberOfPathPoints(), 50);
  int dims[3], rgbDims[3];
  catcher->GetMask()->GetDimensions(dims);
  rgb->GetDimensions(rgbDims);
  EXPECT_EQ(std::vector<int>(dims, dims + 3), std::vector<int>(rgbDims, rgbDims + 3));
  // The result lies inside the stroke: no caught voxel projects outside the circle.
  const pvg::CameraFrame frame(camera);
  vtkDataArray* labels = catcher->GetMask()->GetPointData()->GetScalars();
  std::size_t outside = 0;
  for (vtkIdType i = 0; i < labels->GetNumberOfTuples(); ++i)
  {
    if (labels->GetTuple1(i) != 0)
    {
      double p[3];
      catcher->GetMask()->GetPoint(i, p);
      const auto d = frame.Project({ p[0], p[1], p[2] });
      outside += std::hypot(d[0] - 300, d[1] - 300) > 91.0;
    }
  }
  EXPECT_EQ(outside, 0u);
}

TEST(VolumeCatcher, BadInputGivesAMessageAndEmptyOutputs)
{
  vtkNew<vtkImageData> volume;
  volume->SetDimensions(32, 32, 32);
  volume->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  std::fill_n(static_cast<unsigned char*>(volume->GetScalarPointer()), 32 * 32 * 32, 7);
  double bounds[6];
  volume->GetBounds(bounds);
  pvg::Stroke s;
  s.Camera = pvg::AnatomicalCamera(pvg::AnatomicalView::Anterior, bounds,
                                   { 1, 0, 0, 0, 1, 0, 0, 0, 1 }, 200, 200);
  for (int k = 0; k < 40; ++k)
  {
    s.Points.push_back({ 100 + 30 * std::cos(-k * 0.157), 100 + 30 * std::sin(-k * 0.157) });
  }
  vtkNew<vtkPVGStroke> stroke;
  vtkNew<vtkPVGVolumeCatcher> catcher;
  catcher->SetInputData(volume);
  auto expectError = [&](const char* fragment) {
    catcher->Modified();
    catcher->Update();
    EXPECT_NE(std::string(catcher->GetErrorMessage()).find(fragment), std::string::npos)
      << catcher->GetErrorMessage();
    EXPECT_EQ(catcher->GetMask()->GetNumberOfPoints(), 0);
    EXPECT_EQ(catcher->GetSurface()->GetNumberOfPoints(), 0);
  };
  vtkObject::GlobalWarningDisplayOff();
  expectError("no stroke");
  stroke->SetStroke(s);
  catcher->SetStroke(stroke);
  expectError("constant"); // a constant volume has no boundary to find
  auto* v = static_cast<unsigned char*>(volume->GetScalarPointer());
  for (int i = 0; i < 32 * 32 * 32; i += 3)
  {
    v[i] = 200;
  }
  volume->Modified();
  pvg::Stroke single = s;
  single.Points.resize(1);
  stroke->SetStroke(single);
  expectError("at least 2");
  pvg::Stroke away = s;
  for (auto& p : away.Points)
  {
    p[0] += 1000;
  }
  stroke->SetStroke(away);
  expectError("misses the volume");
  pvg::Stroke inside = s;
  inside.Camera.Position = { 16, 16, 16 };
  stroke->SetStroke(inside);
  expectError("inside the volume");
  vtkNew<vtkImageData> empty;
  catcher->SetInputData(empty);
  stroke->SetStroke(s);
  expectError("empty");
  vtkObject::GlobalWarningDisplayOn();
}
