// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgIllustrateOutputs.h
 * @brief What `pvg illustrate` writes: the section and label PNGs, the source map, the picture
 *        of the opened model with its textured section.
 */
#ifndef pvgIllustrateOutputs_h
#define pvgIllustrateOutputs_h

#include "pvgIllustrationSection.h"
#include "pvgSynthesisImage.h"

#include <string>

namespace pvg
{
class AtomicFile;

namespace cli
{
/// An RGB image (rows bottom-up as VTK holds them, or top first with `topFirst`) as PNG;
/// with `alpha`, pixels whose alpha value is 0 are transparent.
void WriteIllustrationPNG(const SynthesisImage& rgb, const std::vector<unsigned char>* alpha,
                          bool topFirst, AtomicFile& file);

/// The section as RGBA PNG: x (depth) to the right, y (along the stroke) upwards; pixels
/// outside the model transparent.
void WriteSectionPNG(const IllustrationSection& section, AtomicFile& file);
/// The labels through the source map, RGBA, transparent where no label applies.
void WriteLabelsPNG(const IllustrationSection& section, AtomicFile& file);
/// The source map as VTK XML image data: Region, SourcePixel (2 components), Control.
void WriteSourceMap(const IllustrationSection& section, double pixelWorld, AtomicFile& file);

/**
 * Renders the opened model: the pieces on the right of the stroke (and those it did not reach)
 * of the top-level regions, their surface in the mean colour of the region's reference, their
 * caps textured with the section, seen obliquely so that the section faces the viewer; the
 * window is the stroke camera's size.
 */
void WriteOpenedModelPNG(const IllustrationModel& model, const Stroke& stroke,
                         const IllustrationCut& cut, AtomicFile& file);
}
}

#endif
