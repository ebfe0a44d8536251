// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Anatomical views follow the volume's patient orientation (LPS direction cosines).
#include "pvgAnatomicalView.h"
#include "pvgError.h"

#include <gtest/gtest.h>

namespace
{
const double Bounds[6] = { 0, 254, 0, 254, 0, 183 };
const pvg::Direction3 Identity{ 1, 0, 0, 0, 1, 0, 0, 0, 1 };

pvg::Vec3 ViewDirection(const pvg::Camera& c)
{
  return pvg::Normalized(pvg::Sub(c.FocalPoint, c.Position));
}
}

TEST(AnatomicalView, IdentityOrientationUsesLPSAxes)
{
  const pvg::Camera left =
    pvg::AnatomicalCamera(pvg::AnatomicalView::Left, Bounds, Identity, 800, 600);
  // The camera stands on the patient's left (+x in LPS) and looks right, head up.
  EXPECT_NEAR(ViewDirection(left)[0], -1.0, 1e-12);
  EXPECT_NEAR(left.ViewUp[2], 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(left.FocalPoint[0], 127.0);

  const pvg::Camera anterior =
    pvg::AnatomicalCamera(pvg::AnatomicalView::Anterior, Bounds, Identity, 800, 600);
  EXPECT_NEAR(ViewDirection(anterior)[1], 1.0, 1e-12) << "from the front, looking posterior";

  const pvg::Camera superior =
    pvg::AnatomicalCamera(pvg::AnatomicalView::Superior, Bounds, Identity, 800, 600);
  EXPECT_NEAR(ViewDirection(superior)[2], -1.0, 1e-12);
  EXPECT_NEAR(superior.ViewUp[1], -1.0, 1e-12) << "the face up on screen";
}

TEST(AnatomicalView, FlippedOrientationFlipsTheCamera)
{
  // A NIfTI stored RAS-wise reads into ITK with direction diag(-1, -1, 1).
  const pvg::Direction3 ras{ -1, 0, 0, 0, -1, 0, 0, 0, 1 };
  const pvg::Camera left = pvg::AnatomicalCamera(pvg::AnatomicalView::Left, Bounds, ras, 800, 600);
  EXPECT_NEAR(ViewDirection(left)[0], 1.0, 1e-12)
    << "patient left is -x in this volume's index space";
}

TEST(AnatomicalView, WholeVolumeIsInView)
{
  for (const std::string& name : pvg::AnatomicalViewNames())
  {
    const pvg::Camera camera =
      pvg::AnatomicalCamera(pvg::ParseAnatomicalView(name), Bounds, Identity, 300, 900);
    const pvg::CameraFrame frame(camera);
    for (int c = 0; c < 8; ++c)
    {
      const pvg::Vec3 corner{ Bounds[c & 1], Bounds[2 + ((c >> 1) & 1)],
                              Bounds[4 + ((c >> 2) & 1)] };
      const auto p = frame.Project(corner);
      EXPECT_GE(p[0], 0.0) << name;
      EXPECT_LE(p[0], 300.0) << name;
      EXPECT_GE(p[1], 0.0) << name;
      EXPECT_LE(p[1], 900.0) << name;
      const double depth = frame.Depth(corner);
      EXPECT_GT(depth, camera.ClippingRange[0]) << name;
      EXPECT_LT(depth, camera.ClippingRange[1]) << name;
    }
  }
}

TEST(AnatomicalView, NamesParse)
{
  EXPECT_EQ(pvg::ParseAnatomicalView("Posterior"), pvg::AnatomicalView::Posterior);
  EXPECT_EQ(pvg::AnatomicalViewName(pvg::AnatomicalView::Inferior), "inferior");
  EXPECT_THROW(pvg::ParseAnatomicalView("sideways"), pvg::InputError);
}
