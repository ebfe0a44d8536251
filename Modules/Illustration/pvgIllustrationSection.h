// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgIllustrationSection.h
 * @brief The section of a cut through a volumetric illustration, synthesized region by region.
 *
 * Owada, "Practical Volume Graphics", section 4.4: the stroke swept along the view cuts every
 * region's mesh (pvg::CutSolids: closed pieces with labelled caps); the section is
 * parameterised (pvg::SectionGrid) and every region's pixels are synthesized from its
 * reference (PVG::TextureSynthesis, Wei & Levoy with k-coherence):
 * - isotropic (4.4.1): from the selected rectangle of the reference image;
 * - layered (4.4.2): from the part of the image between its two strokes, steered by the
 *   reference control map (2D thin-plate field) and the target control map (the region's 3D
 *   thin-plate depth field sampled on the section); the search is restricted to reference
 *   pixels of the target pixel's depth level (32 levels, indexed beforehand), neighbourhoods
 *   are sampled in the frame of each map's gradient (so the target neighbourhood is rotated
 *   until the two gradients agree), and pixels are visited in order of depth;
 * - oriented (4.4.3): against the slice of the region's reference volume (its top face, made
 *   from the rectangle, swept along the flow) at each pixel's slant to the flow field (the
 *   arrows interpolated), the neighbourhood rotated so that the projected flow agrees
 *   (pvgOrientedGuidance.h).
 *
 * Beyond the dissertation: synthesis is seeded from the model's digest and the stroke, so the
 * same cut always gives the same bytes, whatever the thread count; every pixel records the
 * reference image (its region's) and the pixel it came from (a source map), through which an
 * annotation image aligned with the reference labels the section.
 *
 * Preparation (the exemplars' analysis, the depth fields' solve) depends on the model only
 * and is done once (PreparedIllustration); each cut then costs the cut, the grid and synthesis.
 */
#ifndef pvgIllustrationSection_h
#define pvgIllustrationSection_h

#include "PVGIllustrationModule.h"
#include "pvgIllustrationModel.h"
#include "pvgLayeredGuidance.h"
#include "pvgMeshCut.h"
#include "pvgOrientedGuidance.h"
#include "pvgSectionGrid.h"
#include "pvgTextureExemplar.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pvg
{
struct IllustrationOptions
{
  SectionOptions Section;
  LayeredGuidanceOptions Guidance;
  int Levels = 3;     ///< pyramid levels (the dissertation: three)
  int CoherenceK = 4; ///< k of the k-coherence sets
  /// Stop at the coarsest level: the progressive display's first frame (a quarter size).
  bool Coarse = false;
  /// The depth field is evaluated every FieldStep pixels each way and interpolated
  /// bilinearly between (the field is smooth on that scale); 1 evaluates every pixel. The
  /// coarse preview uses a step of at least its own pixel (4).
  int FieldStep = 2;
  /// Oriented textures: the reference volume, its slices and the flow's singular points.
  OrientedOptions Oriented;
  /// Called now and then with the fraction of synthesis done; return false to stop.
  std::function<bool(double)> Progress;
};

/// What one model needs for every cut: per region its exemplar and (layered) depth field.
class PVGILLUSTRATION_EXPORT PreparedIllustration
{
public:
  struct Region
  {
    std::unique_ptr<TextureExemplar> Exemplar;
    int OffsetX = 0, OffsetY = 0; ///< the exemplar's origin in the reference image
    double Scale = 1.0;           ///< exemplar pixels per image pixel
    std::optional<ThinPlate3> Field;
    /// Oriented: the flow field, the reference volume's slices by slant and their exemplar
    /// (Exemplar stays the rectangle's, which the reference cube shows).
    std::optional<FlowField> Flow;
    std::unique_ptr<OrientedReference> Slices;
    std::unique_ptr<TextureExemplar> SliceExemplar;
    std::string Note;             ///< what is simplified for this region, if anything
    double AnalysisSeconds = 0.0; ///< exemplar analysis (and reference control map)
    double FieldSeconds = 0.0;    ///< the depth field's solve
  };

  /// Analyses every region's reference. Throws pvg::InputError naming the region.
  PreparedIllustration(const IllustrationModel& model, const IllustrationOptions& options);
  const IllustrationModel& Model() const { return *this->Source; }
  const Region& At(std::size_t region) const { return this->Regions[region]; }
  const IllustrationOptions& Options() const { return this->Settings; }

private:
  const IllustrationModel* Source;
  IllustrationOptions Settings;
  std::vector<Region> Regions;
};

struct PVGILLUSTRATION_EXPORT RegionSectionReport
{
  std::string Name;
  TextureType Type = TextureType::Isotropic;
  std::size_t Pixels = 0;           ///< section pixels of the region (at the output's level)
  double Seconds = 0.0;             ///< its synthesis, depth field sampling included
  double FieldSeconds = 0.0;        ///< sampling the depth field (layered)
  std::vector<double> LevelSeconds; ///< per pyramid level, finest first
  std::size_t ExhaustiveSearches = 0;
  std::uint64_t Seed = 0;
  std::string Note;
  double GuidanceSeconds = 0.0;     ///< oriented: the flow, slant and direction per pixel
  std::size_t SingularPixels = 0;   ///< oriented: pixels where the flow vanished (random)
};

/// The synthesized section. Pixels are y * Width + x, x along the sweep, y along the stroke.
struct PVGILLUSTRATION_EXPORT IllustrationSection
{
  int Width = 0, Height = 0;
  int Level = 0;              ///< the pyramid level it was synthesized to (0: full size)
  SynthesisImage Colour;      ///< RGB, 0-255; pixels of no region are 0
  std::vector<int> Region;    ///< region per pixel, -1 for none
  std::vector<int> SourceX;   ///< the reference image pixel each came from (-1 for none)
  std::vector<int> SourceY;   ///< (image coordinates, origin top-left)
  std::vector<float> Control; ///< the target control map (layered pixels; -1 elsewhere)
  SynthesisImage Labels;      ///< RGB label colours through the source map (empty if no labels)
  std::vector<RegionSectionReport> Reports; ///< per region of the model
  double Seconds = 0.0;                     ///< all synthesis of this section
};

/// Synthesizes the section on `grid` (which must be of the same model).
PVGILLUSTRATION_EXPORT IllustrationSection SynthesizeSection(const PreparedIllustration& prepared,
                                                             const SectionGrid& grid,
                                                             const Stroke& stroke);

/// A cut: the pieces, the grid and the section.
struct PVGILLUSTRATION_EXPORT IllustrationCut
{
  CutResult Cut;
  std::unique_ptr<SectionGrid> Grid;
  IllustrationSection Section;
  double CutSeconds = 0.0;
  double GridSeconds = 0.0;
};

/**
 * Cuts the model by the stroke swept along its view (every region's mesh, pvg::CutSolids),
 * parameterises the section and synthesizes it. Throws pvg::InputError (naming `strokeName`)
 * when the stroke misses the model or cannot cut it.
 */
PVGILLUSTRATION_EXPORT IllustrationCut CutIllustration(const PreparedIllustration& prepared,
                                                       const Stroke& stroke,
                                                       const std::string& strokeName);

/// The 64-bit seed of a region's synthesis on a cut: a hash of the model's digest, the stroke
/// (its JSON text) and the region.
PVGILLUSTRATION_EXPORT std::uint64_t SectionSeed(const IllustrationModel& model,
                                                 const Stroke& stroke, std::size_t region);

/// A copy of an image resampled by `scale` (bilinear; pixel centres kept aligned).
PVGILLUSTRATION_EXPORT SynthesisImage ResampleImage(const SynthesisImage& image, double scale);
}

#endif
