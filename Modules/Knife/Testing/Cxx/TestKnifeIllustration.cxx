// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// The knife on an illustration model (section 7.2 with 4.4): the kiwi of Data/Knife (skin,
// flesh and core, nested ellipsoids) sliced across; its pieces closed with the volumes adding
// up; every cap vertex shows the region it lies in (checked against the ellipsoids' equations)
// with that region's colours; the stroke whose sweep is the knife's surface passes through
// the cap. Skipped when gimp-data's patterns are absent.
#include "pvgDataLocator.h"
#include "pvgError.h"
#include "pvgIllustrationModel.h"
#include "pvgIllustrationSection.h"
#include "pvgKnifeCapTexture.h"
#include "pvgKnifeIllustration.h"
#include "pvgKnifeScript.h"
#include "pvgKnifeSession.h"
#include "pvgMeshCut.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <optional>

namespace
{
using namespace pvg;

std::optional<IllustrationModel> LoadKiwi()
{
  const std::string path = FindDataFile("Knife/kiwi.json");
  if (path.empty())
  {
    return std::nullopt;
  }
  try
  {
    return ReadIllustrationModel(path);
  }
  catch (const InputError&)
  {
    return std::nullopt; // gimp-data absent
  }
}

/// Every directed edge once and its reverse once: closed, manifold, consistently oriented.
bool ClosedAndOriented(const IndexedMesh& mesh)
{
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.Triangles)
  {
    for (int e = 0; e < 3; ++e)
    {
      if (++directed[{ t[e], t[(e + 1) % 3] }] > 1)
      {
        return false;
      }
    }
  }
  for (const auto& [edge, count] : directed)
  {
    if (directed.find({ edge.second, edge.first }) == directed.end())
    {
      return false;
    }
  }
  return true;
}

double EllipsoidLevel(const Vec3& p, double a, double b, double c)
{
  return std::sqrt((p[0] / a) * (p[0] / a) + (p[1] / b) * (p[1] / b) + (p[2] / c) * (p[2] / c));
}

TEST(KnifeIllustration, KiwiSliceCapsShowTheRegionsTheyCross)
{
  const std::optional<IllustrationModel> kiwi = LoadKiwi();
  if (!kiwi)
  {
    GTEST_SKIP() << "Data/Knife/kiwi.json or gimp-data's patterns are absent";
  }
  const SolidMesh outer = SolidMesh::FromIndexedMesh(IllustrationOuterSurface(*kiwi), "kiwi");
  const KnifeScript script = ReadKnifeScript(FindDataFile("Knife/kiwi-slice.json"));
  KnifeOutcome outcome = ReplayKnifeScript(outer, script, "kiwi-slice.json");
  ASSERT_EQ(outcome.Pieces.size(), 2u);
  const PreparedIllustration prepared(*kiwi, IllustrationOptions());
  const std::vector<KnifeSection> sections = KnifeSections(prepared, outcome);
  ASSERT_EQ(sections.size(), 1u);
  EXPECT_GT(sections[0].Section.Width, 100);
  KnifeCapTextureOptions options;
  options.EdgeLength = SectionEdgeLength(sections);
  options.SurfaceColour = IllustrationSurfaceColour(*kiwi);
  ASSERT_GT(TextureKnifeCaps(outcome, IllustrationCapColours(sections), options), 2000u);

  double total = 0.0;
  std::array<std::size_t, 3> count{ 0, 0, 0 }, agree{ 0, 0, 0 };
  std::array<Colour3, 3> mean{};
  const int skin = kiwi->FindRegion("skin"), flesh = kiwi->FindRegion("flesh"),
            core = kiwi->FindRegion("core");
  for (const KnifePiece& piece : outcome.Pieces)
  {
    // Refined for texture: still closed with its volume (the cut's doubles may hold zero-area
    // slivers where it passed through vertices, which a new SolidMesh would refuse).
    EXPECT_TRUE(ClosedAndOriented(piece.Mesh));
    EXPECT_NEAR(MeshVolume(piece.Mesh), piece.Volume, 1e-9 * piece.Volume);
    total += MeshVolume(piece.Mesh);
    std::vector<char> onCap(piece.Mesh.Points.size(), 0);
    for (std::size_t t = 0; t < piece.Mesh.Triangles.size(); ++t)
    {
      if (piece.Mesh.Patches[t] == CapPatch)
      {
        for (int v : piece.Mesh.Triangles[t])
        {
          onCap[v] = 1;
        }
      }
    }
    for (std::size_t v = 0; v < onCap.size(); ++v)
    {
      if (!onCap[v])
      {
        continue;
      }
      const Vec3& p = piece.Mesh.Points[v];
      const SectionSample sample = SampleSections(sections, p);
      EXPECT_LT(sample.Distance, 0.01); // the section's surface passes through the cap
      // The region the point lies in, away from the (polygonal) boundaries.
      int expected = -1;
      if (EllipsoidLevel(p, 0.6, 0.2, 0.2) < 0.93)
      {
        expected = core;
      }
      else if (EllipsoidLevel(p, 0.6, 0.2, 0.2) > 1.07 && EllipsoidLevel(p, 0.92, 0.72, 0.72) < 0.97)
      {
        expected = flesh;
      }
      else if (EllipsoidLevel(p, 0.92, 0.72, 0.72) > 1.03 && EllipsoidLevel(p, 1.0, 0.8, 0.8) < 0.98)
      {
        expected = skin;
      }
      if (expected < 0)
      {
        continue;
      }
      const int k = expected == skin ? 0 : (expected == flesh ? 1 : 2);
      ++count[k];
      agree[k] += sample.Region == expected;
      for (int c = 0; c < 3; ++c)
      {
        mean[k][c] += piece.PointColours[v][c];
      }
    }
  }
  EXPECT_NEAR(total, outcome.OriginalVolume, 1e-9 * outcome.OriginalVolume);
  for (int k = 0; k < 3; ++k)
  {
    ASSERT_GT(count[k], 20u) << "region " << k;
    EXPECT_GE(agree[k], 0.98 * count[k]) << "region " << k;
    // The cap's colours there are the region's texture: their mean is near its reference's.
    const int region = k == 0 ? skin : (k == 1 ? flesh : core);
    const Colour3 reference = ReferenceMeanColour(kiwi->Regions[region].Texture);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(mean[k][c] / count[k], reference[c], 0.12) << "region " << k << " channel " << c;
    }
  }
  // Green flesh, bright core.
  EXPECT_GT(mean[1][1] / count[1], mean[1][0] / count[1]);
  EXPECT_GT(mean[2][0] / count[2] + mean[2][1] / count[2], 2 * mean[1][1] / count[1] - 0.2);
}

TEST(KnifeIllustration, TheSectionStrokeFollowsTheKnifesPath)
{
  const std::optional<IllustrationModel> kiwi = LoadKiwi();
  if (!kiwi)
  {
    GTEST_SKIP() << "Data/Knife/kiwi.json or gimp-data's patterns are absent";
  }
  const SolidMesh outer = SolidMesh::FromIndexedMesh(IllustrationOuterSurface(*kiwi), "kiwi");
  const KnifeOutcome outcome = ReplayKnifeScript(
    outer, ReadKnifeScript(FindDataFile("Knife/kiwi-slice.json")), "kiwi-slice.json");
  const Stroke stroke = SectionStrokeOfCut(outcome.Cuts[0], *kiwi);
  EXPECT_TRUE(stroke.Camera.ParallelProjection);
  EXPECT_GT(stroke.Points.size(), 100u);
  // The slice is the plane x = 0.25: a section grid on that stroke lies in it.
  const SectionGrid grid(*kiwi, stroke);
  for (double u : { 0.2, 0.5, 0.8 })
  {
    for (double v : { 0.2, 0.5, 0.8 })
    {
      const Vec3 p = grid.PointAt(u * grid.Width(), v * grid.Height());
      EXPECT_NEAR(p[0], outcome.Cuts[0].Frame.Origin[0], 1e-6);
    }
  }
  // A stroke cut needs its stroke.
  KnifeCutRecord strokeRecord;
  strokeRecord.Mode = "stroke";
  EXPECT_THROW(SectionStrokeOfCut(strokeRecord, *kiwi), InputError);
}
}
