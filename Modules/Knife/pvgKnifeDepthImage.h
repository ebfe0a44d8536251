// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgKnifeDepthImage.h
 * @brief The model seen along the knife's handgrip: an orthographic depth image, its
 * foreground, and the exact Euclidean distance of every foreground pixel to the background.
 *
 * Owada, "Practical Volume Graphics", section 7.2.1, "Computing the knife motion path in skin
 * peel mode", steps 1, 2 and 4: when the knife is put, the scene is rendered offscreen looking
 * along the knife's x axis with its y axis to the right (figure 7.12(b)), the image is split
 * into foreground and background (7.12(c)), and the foreground is eroded by a disc of radius r
 * (7.12(e, f)). Here the rendering is a small z-buffer rasteriser of the model's triangles in
 * plain C++ (deterministic, no OpenGL context): pixel centres inside a triangle's projection
 * take its depth along x, the nearest wins. The erosion by a disc is a threshold of the exact
 * Euclidean distance transform (Felzenszwalb and Huttenlocher, "Distance transforms of sampled
 * functions", Theory of Computing 8, 2012: the lower envelope of parabolas, one pass per axis).
 *
 * Image coordinates: pixel (i, j) has its centre at knife coordinates y = U0 + i * Pixel,
 * z = W0 + j * Pixel (the image's "up" is the knife's z: a mirror of the paper's screen,
 * which changes nothing in the method).
 */
#ifndef pvgKnifeDepthImage_h
#define pvgKnifeDepthImage_h

#include "PVGKnifeModule.h"
#include "pvgKnifeFrame.h"

#include <vector>

namespace pvg
{
struct KnifeImageOptions
{
  /// Pixels along the longer side of the model's extent across the knife's x. 512 resolves a
  /// layer of a hundredth of the model's size to 5 pixels and rasterises 100k triangles in a
  /// few milliseconds.
  int Resolution = 512;
  /// Background pixels around the model's extent on every side.
  int Border = 4;
};

class PVGKNIFE_EXPORT KnifeImage
{
public:
  /// Renders `mesh` along `frame`'s x. Throws pvg::InputError for an empty mesh.
  KnifeImage(const IndexedMesh& mesh, const KnifeFrame& frame,
             const KnifeImageOptions& options = KnifeImageOptions());

  int Width() const { return this->Columns; }
  int Height() const { return this->Rows; }
  double PixelSize() const { return this->Pixel; }
  double U(int i) const { return this->U0 + i * this->Pixel; }
  double W(int j) const { return this->W0 + j * this->Pixel; }

  bool Foreground(int i, int j) const { return this->Mask[j * this->Columns + i] != 0; }
  /// Depth along the knife's x of the nearest surface; +infinity on the background.
  double Depth(int i, int j) const { return this->DepthBuffer[j * this->Columns + i]; }
  /// Euclidean distance (world units) from pixel centre (i, j) to the nearest background
  /// pixel centre; 0 on the background.
  double Distance(int i, int j) const { return this->Pixel * this->Edt[j * this->Columns + i]; }

  /// Whether the knife-plane point (y, z) lies in the foreground (its nearest pixel does).
  bool InForeground(double y, double z) const;
  /// Distance() interpolated bilinearly at (y, z): continuous, for the contour follower.
  double SampleDistance(double y, double z) const;
  /// Extent of the image in knife coordinates (ymin, ymax, zmin, zmax) of pixel centres.
  std::array<double, 4> Extent() const;

private:
  int Columns = 0, Rows = 0;
  double Pixel = 1.0, U0 = 0.0, W0 = 0.0;
  std::vector<double> DepthBuffer;
  std::vector<unsigned char> Mask;
  std::vector<double> Edt;
};

/**
 * Squared Euclidean distance transform of a binary image in place: on input 0 for the sites
 * (background) and a large value elsewhere; on output each pixel's squared distance, in pixels,
 * to the nearest site. Exact (Felzenszwalb and Huttenlocher 2012), O(width * height).
 */
PVGKNIFE_EXPORT void SquaredDistanceTransform(std::vector<double>& image, int width, int height);
}

#endif
