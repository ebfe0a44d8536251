// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Illustration models written on the fly for the tests and the benchmark: nested spheres (an
// egg: isotropic white, layered yolk), reference images (synthetic or GIMP patterns), strokes.
#ifndef pvgIllustrationTestModels_h
#define pvgIllustrationTestModels_h

#include "pvgIllustrationModel.h"
#include "pvgIllustrationSection.h"
#include "pvgSynthesisImage.h"

#include <string>

namespace pvg
{
namespace test
{
/// A fresh, empty folder under the build's Testing/Temporary (or /tmp).
std::string ScratchFolder(const std::string& name);
void WritePLY(const std::string& path, const IndexedMesh& mesh);
/// An image with rows top first (1 or 3 channels, 0-255) as PNG.
void WritePNG(const std::string& path, const SynthesisImage& image);
/// A textured grey-green pattern (value noise at two scales), deterministic.
SynthesisImage NoiseImage(int width, int height, std::uint64_t seed);
/**
 * A reference whose colour encodes its depth band: between rows `upper` and `lower` (the
 * strokes of a layered texture) `bands` horizontal bands, band b red = 20 + 20 b, with a
 * green and blue texture (noise) so that neighbourhoods are not flat.
 */
SynthesisImage BandImage(int width, int height, int upper, int lower, int bands);
/// The band of a band image's red value (-1 when it is none).
int BandOfRed(float red, int bands);

/// What the egg's section tests count over a section of a model made by WriteEgg.
struct EggSectionCounts
{
  std::size_t Region = 0;   ///< pixels in a region
  std::size_t Unfilled = 0; ///< pixels in a region without a source pixel
  std::size_t SourceOutside = 0; ///< pixels in no region that name a source pixel
  std::size_t Copies = 0;   ///< region pixels whose colour is the reference pixel they name
  std::size_t Yolk = 0;     ///< pixels of region 1, the layered yolk
  std::size_t Within = 0;   ///< yolk pixels whose band is within one of their depth's band
};
EggSectionCounts CountEggSection(const IllustrationModel& model, const IllustrationSection& s,
                                 int bands);

struct EggFiles
{
  std::string Model; ///< the model file
  std::string Folder;
};
/**
 * An egg: "white", a sphere of radius 1 about the origin (isotropic, `whiteImage`, rect the
 * whole image), and "yolk", a sphere of radius `yolk` inside it (layered, `yolkImage` with
 * strokes along rows 4 and height-5: upper bound the yolk's surface, lower bound a short
 * polyline through the centre). `extra` is appended to the yolk's texture object (JSON text
 * beginning with a comma, e.g. ", \"labels\": \"l.png\"").
 */
EggFiles WriteEgg(const std::string& folder, const SynthesisImage& whiteImage,
                  const SynthesisImage& yolkImage, double yolk = 0.5,
                  const std::string& extra = "");
/**
 * Fibre cross-sections: dark discs (radius 1.5 to 3 px) scattered at random (seeded) over a
 * light noisy ground, RGB; an isotropic image, the kind an oriented texture's rectangle holds.
 */
SynthesisImage DotsImage(int width, int height, std::uint64_t seed);
/**
 * A ball of meat: one region "meat", a sphere of radius 1 about the origin, oriented, `image`
 * (rect the whole image) with the given arrows ([x, y, z] at, [dx, dy, dz] direction each).
 */
EggFiles WriteFibreBall(const std::string& folder, const SynthesisImage& image,
                        const std::vector<FlowArrow>& arrows);
/// The stroke across the egg seen from above (parallel camera down -z), along y = `y`.
Stroke EggStroke(double y = 0.0);
}
}

#endif
