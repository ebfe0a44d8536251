// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Oriented textures (dissertation, section 4.4.3): the flow field from arrows (3D thin-plate,
// its fallbacks, singular points), the reference volume's slices by slant, and the acceptance
// of the issue: on a section along the flow the structure-tensor orientation follows the
// projected flow within 15 degrees on at least 80 % of pixels; a section across the flow shows
// no dominant orientation; the same cut gives the same bytes with 1 and 2 threads.
#include "pvgError.h"
#include "pvgIllustrationModel.h"
#include "pvgIllustrationQuality.h"
#include "pvgIllustrationSection.h"
#include "pvgIllustrationTestModels.h"
#include "pvgOrientedGuidance.h"
#include "pvgStructureTensor.h"

#include <vtkSMPTools.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace
{
std::vector<pvg::FlowArrow> ConstantArrows(const pvg::Vec3& direction)
{
  // Four arrows at the corners of a tetrahedron inside the ball: a 3D thin-plate per component.
  std::vector<pvg::FlowArrow> arrows;
  for (const pvg::Vec3& at : std::vector<pvg::Vec3>{
         { 0.5, 0.5, 0.5 }, { -0.5, -0.5, 0.5 }, { -0.5, 0.5, -0.5 }, { 0.5, -0.5, -0.5 } })
  {
    arrows.push_back({ at, direction });
  }
  return arrows;
}

pvg::IllustrationOptions Options()
{
  pvg::IllustrationOptions options;
  options.Section.PixelSize = 1.0 / 150.0; // sections about 150x210: quick tests
  return options;
}

struct Measured
{
  std::size_t Pixels = 0, Following = 0;
  double Coherence = 0.0;
};

// The structure tensor (sigma 2.5 px) of the ball's section against the projected flow.
Measured Measure(const pvg::IllustrationCut& cut, const pvg::FlowField& flow)
{
  const pvg::IllustrationSection& s = cut.Section;
  std::vector<unsigned char> mask(s.Region.size());
  for (std::size_t i = 0; i < mask.size(); ++i)
  {
    mask[i] = s.Region[i] == 0;
  }
  const pvg::StructureTensorField field = pvg::StructureTensor(s.Colour, 2.5, &mask);
  Measured m;
  m.Coherence = pvg::GlobalCoherence(field, &mask);
  const pvg::SectionGrid& grid = *cut.Grid;
  for (int y = 0; y < s.Height; ++y)
  {
    for (int x = 0; x < s.Width; ++x)
    {
      const std::size_t i = static_cast<std::size_t>(y) * s.Width + x;
      if (!mask[i] || field.Jxx[i] + field.Jyy[i] <= 0)
      {
        continue;
      }
      const double cx = x + 0.5, cy = y + 0.5;
      const pvg::Vec3 ex =
        pvg::Normalized(pvg::Sub(grid.PointAt(cx + 0.5, cy), grid.PointAt(cx - 0.5, cy)));
      const pvg::Vec3 ey =
        pvg::Normalized(pvg::Sub(grid.PointAt(cx, cy + 0.5), grid.PointAt(cx, cy - 0.5)));
      const pvg::Vec3 f = flow.Evaluate(grid.PointAt(cx, cy));
      const double expected = std::atan2(pvg::Dot(f, ey), pvg::Dot(f, ex));
      ++m.Pixels;
      m.Following += pvg::OrientationDifference(field.Orientation(i), expected) <= M_PI / 12;
    }
  }
  return m;
}
}

TEST(OrientedSynthesis, FlowFieldFromArrows)
{
  // Constant arrows spanning 3D: the thin-plate reproduces the constant everywhere.
  const pvg::FlowField constant(ConstantArrows({ 2, 0, 2 }), 2.0);
  EXPECT_EQ(constant.Method(), "thin-plate 3D");
  for (const pvg::Vec3& p : std::vector<pvg::Vec3>{ { 0, 0, 0 }, { 0.9, -0.3, 0.1 } })
  {
    const pvg::Vec3 f = constant.Evaluate(p);
    EXPECT_NEAR(f[0], std::sqrt(0.5), 1e-9);
    EXPECT_NEAR(f[1], 0.0, 1e-9);
    EXPECT_NEAR(f[2], std::sqrt(0.5), 1e-9);
  }
  // Arrows drawn on one section (coplanar, turning): a 2D thin-plate in their plane that
  // interpolates each arrow and is the same across the plane.
  std::vector<pvg::FlowArrow> plane = { { { -0.5, 0, -0.5 }, { 1, 0, 0 } },
                                        { { 0.5, 0, -0.5 }, { 1, 0, 1 } },
                                        { { 0.5, 0, 0.5 }, { 0, 0, 1 } },
                                        { { -0.5, 0, 0.5 }, { 1, 0, 1 } } };
  const pvg::FlowField turning(plane, 2.0);
  EXPECT_EQ(turning.Method(), "thin-plate 2D (coplanar arrows)");
  for (const pvg::FlowArrow& a : plane)
  {
    const pvg::Vec3 f = turning.Evaluate(a.At), g = turning.Evaluate({ a.At[0], 0.7, a.At[2] });
    const pvg::Vec3 e = pvg::Normalized(a.Direction);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(f[k], e[k], 1e-6);
      EXPECT_NEAR(g[k], e[k], 1e-6);
    }
  }
  // Two arrows: inverse distance, exact at each, in between a blend.
  const pvg::FlowField two({ { { 0, 0, 0 }, { 1, 0, 0 } }, { { 1, 0, 0 }, { 0, 1, 0 } } }, 2.0);
  EXPECT_EQ(two.Method(), "inverse distance");
  EXPECT_NEAR(two.Evaluate({ 0, 0, 0 })[0], 1.0, 1e-12);
  const pvg::Vec3 mid = two.Evaluate({ 0.5, 0, 0 });
  EXPECT_NEAR(mid[0], std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(mid[1], std::sqrt(0.5), 1e-9);
  // Opposite arrows cancel midway: a singular point gets a unit random orientation, the same
  // at the same position, another elsewhere.
  const pvg::FlowField opposite(
    { { { -1, 0, 0 }, { 0, 0, 1 } }, { { 1, 0, 0 }, { 0, 0, -1 } } }, 2.0);
  bool singular = false;
  const pvg::Vec3 r0 = opposite.Evaluate({ 0, 0, 0 }, &singular);
  EXPECT_TRUE(singular);
  EXPECT_NEAR(pvg::Norm(r0), 1.0, 1e-12);
  EXPECT_EQ(r0, opposite.Evaluate({ 0, 0, 0 }));
  const pvg::Vec3 r1 = opposite.Evaluate({ 0, 0.5, 0 }, &singular);
  EXPECT_TRUE(singular);
  EXPECT_NE(r0, r1);
  opposite.Evaluate({ -0.9, 0, 0 }, &singular);
  EXPECT_FALSE(singular);
  EXPECT_THROW(pvg::FlowField({}, 1.0), pvg::InputError);
}

TEST(OrientedSynthesis, SlicesOfTheReferenceVolume)
{
  EXPECT_EQ(pvg::SlantBin(0.0, 16), 0);
  EXPECT_EQ(pvg::SlantBin(M_PI / 2, 16), 16);
  EXPECT_EQ(pvg::SlantBin(M_PI / 64 * 0.99, 16), 0);
  EXPECT_EQ(pvg::SlantBin(M_PI / 64 * 1.01, 16), 1);
  const pvg::TextureExemplar exemplar(pvg::test::DotsImage(64, 64, 5));
  const pvg::OrientedReference ref = pvg::MakeOrientedReference(exemplar, 42);
  ASSERT_EQ(ref.Bins, 17);
  ASSERT_EQ(ref.Top.Width, 64);
  EXPECT_EQ(ref.Slices.Width, 17 * 51);
  EXPECT_EQ(ref.Slices.Height, 51);
  // Slant 0 is the top face's centre; slant pi/2 repeats one row of it along x (the flow).
  const int pad = 3;
  for (int j = 0; j < 45; ++j)
  {
    for (int i = 0; i < 45; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_FLOAT_EQ(ref.Slices.Pixel(pad + i, pad + j)[c], ref.Top.Pixel(10 + j, 10 + i)[c]);
        EXPECT_FLOAT_EQ(ref.Slices.Pixel(16 * 51 + pad + i, pad + j)[c],
                        ref.Slices.Pixel(16 * 51 + pad, pad + j)[c]);
      }
    }
  }
  EXPECT_EQ(ref.Admissible[0], 0);
  EXPECT_EQ(ref.Admissible[static_cast<std::size_t>(pad) * ref.Slices.Width + pad], 1);
  // The top face is a synthesis of the exemplar: each pixel a copy of its source.
  for (std::size_t i = 0; i < ref.Top.PixelCount(); ++i)
  {
    const float* e = exemplar.Level(0).Colour.Values.data() + 3 * ref.TopSource[i];
    ASSERT_EQ(e[0], ref.Top.Values[3 * i]);
  }
}

TEST(OrientedSynthesis, AlongTheFlowFollowsItAcrossHasNoOrientation)
{
  // Dots (fibre cross-sections) swept along the flow make fibres. The egg stroke cuts the
  // plane y = 0.05 (x along the stroke, z along the sweep).
  const pvg::SynthesisImage dots = pvg::test::DotsImage(96, 96, 11);
  struct Case
  {
    const char* Name;
    pvg::Vec3 Flow;
  };
  Measured along, across;
  for (const Case& c : { Case{ "along", { 1, 0, 1 } }, Case{ "across", { 0, 1, 0 } } })
  {
    const auto files = pvg::test::WriteFibreBall(pvg::test::ScratchFolder(std::string("oriented-") +
                                                                          c.Name),
                                                 dots, ConstantArrows(c.Flow));
    const pvg::IllustrationModel model = pvg::ReadIllustrationModel(files.Model);
    const pvg::PreparedIllustration prepared(model, Options());
    const pvg::IllustrationCut cut =
      pvg::CutIllustration(prepared, pvg::test::EggStroke(0.05), "stroke");
    const pvg::RegionSectionReport& report = cut.Section.Reports.at(0);
    EXPECT_GT(report.Pixels, 15000u);
    EXPECT_EQ(report.SingularPixels, 0u);
    EXPECT_TRUE(report.Note.empty()) << report.Note;
    // Every pixel a copy of the reference pixel its source map names (through the slices and
    // the top face).
    std::size_t copies = 0, pixels = 0;
    for (std::size_t i = 0; i < cut.Section.Region.size(); ++i)
    {
      if (cut.Section.Region[i] == 0)
      {
        ++pixels;
        const float* p = dots.Pixel(cut.Section.SourceX[i], cut.Section.SourceY[i]);
        copies += std::abs(p[0] - cut.Section.Colour.Values[3 * i]) < 40.0f;
      }
    }
    // Slices are bilinear samples of the top face (not copies); most are near their source.
    EXPECT_GT(copies, pixels * 7 / 10) << c.Name;
    (c.Name[1] == 'l' ? along : across) = Measure(cut, *prepared.At(0).Flow);
    // The project's quality measure agrees: the whole section is along (slant pi/2 >= 3pi/8)
    // or across (slant 0) the flow.
    const pvg::RegionQuality q = pvg::MeasureRegionQuality(prepared, *cut.Grid, cut.Section, 0);
    if (c.Name[1] == 'l')
    {
      EXPECT_EQ(q.AcrossPixels, 0u);
      EXPECT_GE(static_cast<double>(q.AlongFollowing), 0.8 * q.AlongPixels);
      EXPECT_GT(q.AlongPixels, 15000u);
    }
    else
    {
      EXPECT_EQ(q.AlongPixels, 0u);
      EXPECT_EQ(q.AcrossPixels, q.Pixels);
      EXPECT_LT(q.AcrossCoherence, 0.15);
    }
  }
  // The reference's own coherence: the level of "no dominant orientation" for an isotropic
  // image of this kind.
  const double referenceCoherence =
    pvg::GlobalCoherence(pvg::StructureTensor(dots, 2.5));
  std::cout << "oriented faithfulness: along the flow " << along.Following << " of "
            << along.Pixels << " pixels within 15 deg, global coherence " << along.Coherence
            << "; across " << across.Coherence << "; reference " << referenceCoherence << "\n";
  EXPECT_GE(static_cast<double>(along.Following), 0.8 * along.Pixels);
  // No dominant orientation: below 0.15 (the isotropic reference measures a few hundredths;
  // a section with its pixels' orientations spread no wider than +-45 degrees would exceed
  // 0.6), and far below the section along the flow.
  EXPECT_LT(across.Coherence, 0.15);
  EXPECT_GT(along.Coherence, 3 * across.Coherence);
}

TEST(OrientedSynthesis, SameCutSameBytesWithOneAndTwoThreads)
{
  const auto files = pvg::test::WriteFibreBall(pvg::test::ScratchFolder("oriented-threads"),
                                               pvg::test::DotsImage(64, 64, 3),
                                               ConstantArrows({ 1, 0.5, 0.3 }));
  const pvg::IllustrationModel model = pvg::ReadIllustrationModel(files.Model);
  std::vector<pvg::IllustrationSection> sections;
  for (int threads : { 1, 2 })
  {
    vtkSMPTools::Initialize(threads);
    const pvg::PreparedIllustration prepared(model, Options());
    sections.push_back(
      pvg::CutIllustration(prepared, pvg::test::EggStroke(-0.2), "stroke").Section);
  }
  vtkSMPTools::Initialize(0);
  EXPECT_EQ(sections[0].Colour.Values, sections[1].Colour.Values);
  EXPECT_EQ(sections[0].SourceX, sections[1].SourceX);
  EXPECT_EQ(sections[0].SourceY, sections[1].SourceY);
}
