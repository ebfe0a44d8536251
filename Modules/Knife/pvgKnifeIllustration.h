// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgKnifeIllustration.h
 * @brief The knife on a volumetric illustration model: its outer surface is cut and every cap
 * is textured by the illustration section of that cut.
 *
 * Owada, "Practical Volume Graphics", section 7.2 ("if the model is a volumetric illustration
 * model, the cross-section is textured as in chapter 4"). Every knife cut is a path swept along
 * the knife's x (pvgKnifePath.h), every stroke cut a stroke swept along its view: both are the
 * swept surfaces the illustration section is defined on (section 4.4, pvgSectionGrid.h). A
 * knife cut becomes the stroke of a parallel view looking along the knife's x (the path, in
 * knife coordinates y and z, drawn at 500 display pixels per model size, clipped to the model's
 * box); its section is synthesized region by region (pvg::SynthesizeSection, seeded from the
 * model and that stroke: the same cut gives the same texture). A cap vertex takes the section's
 * colour where it lies on the section (pvg::SectionGrid::ParameterOf, bilinear over the
 * section's pixels of a region); with several cuts, the section whose surface passes nearest.
 */
#ifndef pvgKnifeIllustration_h
#define pvgKnifeIllustration_h

#include "PVGKnifeModule.h"
#include "pvgIllustrationSection.h"
#include "pvgKnifeCapTexture.h"
#include "pvgKnifeSession.h"

#include <memory>
#include <vector>

namespace pvg
{
/// The model's outer surface: the meshes of its top-level regions (outward, closed).
PVGKNIFE_EXPORT IndexedMesh IllustrationOuterSurface(const IllustrationModel& model);

/// The colour the outer surface is drawn in: the mean of the first top-level region's reference.
PVGKNIFE_EXPORT Colour3 IllustrationSurfaceColour(const IllustrationModel& model);

/**
 * The stroke whose sweep is the cut's surface: for a knife cut (normal or skin peel) a parallel
 * view along the knife's x; for a stroke cut, `strokeCut` (required then). Throws
 * pvg::InputError when the cut's path does not cross the model's box.
 */
PVGKNIFE_EXPORT Stroke SectionStrokeOfCut(const KnifeCutRecord& record,
                                          const IllustrationModel& model,
                                          const Stroke* strokeCut = nullptr);

/// One cut's section on the illustration model.
struct PVGKNIFE_EXPORT KnifeSection
{
  Stroke SectionStroke;
  std::unique_ptr<SectionGrid> Grid;
  IllustrationSection Section;
};

/// The sections of every cut of `outcome` (`strokeCut`: the stroke of a stroke cut).
PVGKNIFE_EXPORT std::vector<KnifeSection> KnifeSections(const PreparedIllustration& prepared,
                                                        const KnifeOutcome& outcome,
                                                        const Stroke* strokeCut = nullptr);

/// What a cap point shows: its colour and the region of the section pixel it lies on.
struct PVGKNIFE_EXPORT SectionSample
{
  Colour3 Colour{ 0.5, 0.5, 0.5 };
  int Region = -1;          ///< -1 where no section pixel of a region lies within 4 pixels
  std::size_t Cut = 0;      ///< the section it was taken from
  double Distance = 0.0;    ///< from the point to that section's surface (model units)
};

/// Samples the sections at a point of a cap.
PVGKNIFE_EXPORT SectionSample SampleSections(const std::vector<KnifeSection>& sections,
                                             const Vec3& point);

/// The colour function of the caps (`sections` must outlive it).
PVGKNIFE_EXPORT CapColourFunction IllustrationCapColours(
  const std::vector<KnifeSection>& sections);

/// The cap refinement length for these sections: two section pixels.
PVGKNIFE_EXPORT double SectionEdgeLength(const std::vector<KnifeSection>& sections);
}

#endif
