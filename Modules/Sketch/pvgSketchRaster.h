// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgSketchRaster.h
 * @brief 2D rasters the sketch operations work on: polygon masks and distance transforms.
 *
 * Owada's Create and Cut are 2D image operations on the screen (dissertation, section 3.4):
 * the drawn region is a binary image, its signed distance field gives the medial axis, and
 * the cut's "delete" region is a binary image the voxels are projected into. A Raster covers
 * a rectangle of a plane (screen pixels or world units) with square cells.
 */
#ifndef pvgSketchRaster_h
#define pvgSketchRaster_h

#include "PVGSketchModule.h"
#include "pvgStrokeGeometry.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace pvg
{
/// A grid of values over the rectangle [X0, X0 + Width * Cell) x [Y0, Y0 + Height * Cell);
/// value (x, y) is the cell whose centre is (X0 + (x + 0.5) Cell, Y0 + (y + 0.5) Cell).
template<class T>
struct Raster
{
  double X0 = 0.0, Y0 = 0.0, Cell = 1.0;
  int Width = 0, Height = 0;
  std::vector<T> Values;

  void Resize(int width, int height, T value)
  {
    this->Width = width;
    this->Height = height;
    this->Values.assign(std::size_t(width) * height, value);
  }
  T& operator()(int x, int y) { return this->Values[std::size_t(y) * this->Width + x]; }
  const T& operator()(int x, int y) const { return this->Values[std::size_t(y) * this->Width + x]; }
  /// The value of the cell holding a plane point, or `outside` beyond the rectangle.
  T Lookup(double px, double py, T outside) const
  {
    const double fx = (px - this->X0) / this->Cell, fy = (py - this->Y0) / this->Cell;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < this->Width && fy < this->Height))
    {
      return outside;
    }
    return (*this)(int(fx), int(fy));
  }
  /// Bilinear interpolation between cell centres (clamped at the border).
  double Interpolate(double px, double py, double outside) const
  {
    double fx = (px - this->X0) / this->Cell - 0.5, fy = (py - this->Y0) / this->Cell - 0.5;
    if (!(fx > -1.0 && fy > -1.0 && fx < this->Width && fy < this->Height))
    {
      return outside;
    }
    fx = std::max(0.0, std::min(fx, this->Width - 1.0));
    fy = std::max(0.0, std::min(fy, this->Height - 1.0));
    const int x = std::min(int(fx), this->Width - 2 < 0 ? 0 : this->Width - 2);
    const int y = std::min(int(fy), this->Height - 2 < 0 ? 0 : this->Height - 2);
    const double u = fx - x, v = fy - y;
    const int x1 = std::min(x + 1, this->Width - 1), y1 = std::min(y + 1, this->Height - 1);
    return (1 - v) * ((1 - u) * double((*this)(x, y)) + u * double((*this)(x1, y))) +
      v * ((1 - u) * double((*this)(x, y1)) + u * double((*this)(x1, y1)));
  }
};

using Mask2 = Raster<std::uint8_t>;
using Field2 = Raster<float>;

/// A raster covering the bounding box of polygons plus `margin` cells, with cells of `cell`.
PVGSKETCH_EXPORT Mask2 MaskAround(const std::vector<Polyline2>& polygons, double cell, int margin);

/// Sets to 1 the cells whose centre lies inside the polygons by the even-odd rule (nested
/// contours leave holes); each polygon is closed implicitly.
PVGSKETCH_EXPORT void FillEvenOdd(Mask2& mask, const std::vector<Polyline2>& polygons);

/// Whether a point lies inside a closed polygon (even-odd).
PVGSKETCH_EXPORT bool InsidePolygon(const Polyline2& polygon, const Point2& p);

/**
 * Squared Euclidean distance transform with offsets (Felzenszwalb and Huttenlocher's lower
 * envelope of parabolas, applied along x then y): D(p) = min_q |p - q|^2 + f(q), in cells^2.
 * Cells that are not seeds hold +infinity. With f = 0 on a set it is the squared distance to
 * the set; with f = -r^2 on ball centres, -D is the squared height of the union of balls.
 */
PVGSKETCH_EXPORT void DistanceTransform2D(Field2& f);

/// Distance (in cells) from each cell inside the mask to the nearest cell outside, minus half a
/// cell (the boundary lies between cells); 0 outside.
PVGSKETCH_EXPORT Field2 InsideDistance(const Mask2& mask);

/// Ridge cells of an inside distance field (the approximate medial axis of section 3.4): cells
/// from which no neighbour's distance rises with a slope near 1, i.e. centres of maximal balls.
/// Cells with distance < minimum are skipped.
PVGSKETCH_EXPORT Mask2 DistanceRidges(const Field2& distance, double minimum = 0.5);

/// 1D version used along rows and columns: in place over `n` values `stride` apart.
PVGSKETCH_EXPORT void DistanceTransform1D(float* f, int n, std::ptrdiff_t stride,
                                          std::vector<float>& scratch, std::vector<int>& v,
                                          std::vector<float>& z);
}

#endif
