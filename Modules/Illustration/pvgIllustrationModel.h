// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgIllustrationModel.h
 * @brief A volumetric illustration model: closed meshes delimiting regions, each with a texture
 *        type, a 2D reference image and its guidance; read from JSON and validated.
 *
 * Owada, "Practical Volume Graphics", chapter 4 (Owada, Nielsen, Okabe, Igarashi, "Volumetric
 * illustration: designing 3D models with internal textures", SIGGRAPH 2004): a model is a set
 * of surface meshes; a region is the inside of its mesh less the insides of the regions
 * `inside_of` it. Each region has an isotropic, layered or oriented texture (section 4.3.4).
 *
 * The file (Documentation/formats.md, "Illustration model"):
 * ```
 * {"format": "pvg-illustration", "version": 1,
 *  "regions": [
 *   {"name": "white", "mesh": "white.ply",
 *    "texture": {"type": "isotropic", "image": "white.png", "rect": [x0, y0, x1, y1]}},
 *   {"name": "yolk", "mesh": "yolk.ply", "inside_of": "white",
 *    "texture": {"type": "layered", "image": "yolk.png",
 *                "image_upper": [[x, y], ...], "image_lower": [[x, y], ...],
 *                "upper": {"surface": "yolk"}, "lower": {"polyline": [[x, y, z], ...]}}}]}
 * ```
 * Paths are relative to the model file; "gimp:Stone/granite1.pat" names an installed GIMP
 * pattern (pvg::FindGimpPattern) and "data:NAME" a data file PVG finds (pvg::FindDataFile).
 * Image pixel coordinates have their origin at the top-left; 3D coordinates are the meshes'.
 *
 * Validation throws pvg::InputError with one line naming the file and the field: a missing
 * or unreadable image or mesh, a region without texture, an unknown texture type, a
 * rectangle outside its image, a mesh that is not a closed, manifold, self-intersection-free
 * solid (pvg::SolidMesh's checks), regions whose surfaces intersect, a region `inside_of` a
 * region it does not lie in or an unknown one, a cycle of `inside_of`, guidance points outside
 * the image, a layered bound naming an unknown surface.
 */
#ifndef pvgIllustrationModel_h
#define pvgIllustrationModel_h

#include "PVGIllustrationModule.h"
#include "pvgSolidMesh.h"
#include "pvgStrokeGeometry.h"
#include "pvgSynthesisImage.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace pvg
{
/// The three texture types of the dissertation (section 4.3.4).
enum class TextureType
{
  Isotropic,
  Layered,
  Oriented
};

/// "isotropic", "layered", "oriented".
PVGILLUSTRATION_EXPORT const char* TextureTypeName(TextureType type);

/// How a texture's section pixels are made: pixel-based (Wei-Levoy with k-coherence, chapter 4)
/// or patch-based on irregularly sampled images (appendix A; isotropic and layered only).
enum class TextureMethod
{
  Pixel,
  Patch
};

/// A layered texture's bound on the model: a region's surface, or a 3D polyline.
struct PVGILLUSTRATION_EXPORT ModelBound
{
  std::string Surface;      ///< region whose mesh is the bound ("" for a polyline)
  int SurfaceRegion = -1;   ///< its index
  std::vector<Vec3> Points; ///< the polyline (at least 2 points) when Surface is ""
};

/// A flow arrow of an oriented texture, in model coordinates.
struct PVGILLUSTRATION_EXPORT FlowArrow
{
  Vec3 At{ 0, 0, 0 };
  Vec3 Direction{ 0, 0, 1 }; ///< non-zero
};

struct PVGILLUSTRATION_EXPORT RegionTexture
{
  TextureType Type = TextureType::Isotropic;
  std::string Image;             ///< as written in the file
  std::string ImagePath;         ///< resolved
  SynthesisImage Reference;      ///< the whole image, rows top first (image coordinates)
  std::array<int, 4> Rect{};     ///< x0, y0, x1, y1: pixels x0 <= x < x1, y0 <= y < y1
  Polyline2 ImageUpper;          ///< layered: depth 0 on the image (pixels, top-left origin)
  Polyline2 ImageLower;          ///< layered: depth 1
  ModelBound Upper, Lower;       ///< layered: depth 0 and 1 on the model
  std::vector<FlowArrow> Arrows; ///< oriented
  std::string Labels;            ///< optional annotation image, as written
  std::string LabelsPath;        ///< resolved
  SynthesisImage LabelImage;     ///< aligned with Reference (same size), rows top first
  double Scale = 1.0;            ///< the reference is resampled by this factor before use
  TextureMethod Method = TextureMethod::Pixel; ///< "method": "pixel" (default) or "patch"
};

struct PVGILLUSTRATION_EXPORT IllustrationRegion
{
  std::string Name;
  std::string Mesh;     ///< as written
  std::string MeshPath; ///< resolved
  SolidMesh Solid;
  IndexedMesh Surface; ///< the solid's triangles in doubles (outward), for point and ray tests
  int Parent = -1;     ///< index of the region it lies `inside_of`, -1 for a top-level region
  int Depth = 0;       ///< nesting depth: 0 for top-level regions
  RegionTexture Texture;
};

struct PVGILLUSTRATION_EXPORT IllustrationModel
{
  std::string Path; ///< the model file ("" when parsed from text)
  std::vector<IllustrationRegion> Regions;
  /// A 64-bit digest of the model's text and its meshes' and images' contents: what synthesis
  /// is seeded from, so the same model and cut always give the same section.
  std::uint64_t Digest = 0;
  /// Bytes on disk of the model file plus its own meshes and images (the dissertation's
  /// Table 1 compares this with voxels); installed files it names (gimp:, data:) count too.
  std::uintmax_t BytesOnDisk = 0;

  /// Bounds of all regions' meshes (xmin, xmax, ymin, ymax, zmin, zmax).
  std::array<double, 6> Bounds() const;
  /// Index of a region by name, or -1.
  int FindRegion(const std::string& name) const;
};

/// Resolves a path of a model file: "gimp:REL" (installed GIMP patterns), "data:NAME"
/// (pvg::FindDataFile), an absolute path, or one relative to `baseDirectory`. Throws
/// pvg::InputError naming `source` and `field` when a gimp: or data: file is not installed.
PVGILLUSTRATION_EXPORT std::string ResolveModelPath(const std::string& spec,
                                                    const std::string& baseDirectory,
                                                    const std::string& source,
                                                    const std::string& field);

/// Parses and validates a model; files are resolved against `baseDirectory`.
PVGILLUSTRATION_EXPORT IllustrationModel ParseIllustrationModel(const std::string& text,
                                                                const std::string& source,
                                                                const std::string& baseDirectory);

/// Reads and validates a model file (ParseIllustrationModel with the file's folder).
PVGILLUSTRATION_EXPORT IllustrationModel ReadIllustrationModel(const std::string& path);

/// Reads an image for a model (PNG or GIMP pattern) as rows top first. Throws pvg::InputError.
PVGILLUSTRATION_EXPORT SynthesisImage ReadModelImage(const std::string& path);

/// The mean colour (0-1 RGB) of the part of a region's reference that synthesis uses (its
/// rectangle; the whole image for layered textures): the colour its surface is drawn in.
PVGILLUSTRATION_EXPORT std::array<double, 3> ReferenceMeanColour(const RegionTexture& texture);
}

#endif
