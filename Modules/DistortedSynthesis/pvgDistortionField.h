// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgDistortionField.h
 * @brief The distortion field of distorted texture synthesis (dissertation, appendix A.2): a
 *        scale function and an orientation function of 2D position, and the "curvy field" tool
 *        that makes both from two curves (appendix A.3, figure A.5).
 *
 * Positions are output pixels (x right, y down, origin top-left). At a position, the field says
 * how the exemplar is laid down there: an exemplar vector v becomes s R(theta) v, s the scale
 * (output pixels per exemplar pixel) and theta the angle of the exemplar's x axis, measured from
 * the output's x axis towards its y axis (clockwise on screen).
 *
 * Curvy field: value 0 on the first curve and 1 on the second, linearly interpolated by
 * distances: f = d0 / (d0 + d1), the distances signed (negative on the far side of a curve, so
 * f keeps growing linearly past both curves instead of folding back); the far side of curve 0
 * is where the segment to the nearest point of curve 1 crosses curve 0. Scale is 1 / |grad f|
 * (the local distance between the curves) normalised so that its median over the band between
 * the curves is the curves' "scale" (default 1), clamped to [1/4, 4] times that; orientation
 * is the gradient's direction ("along": the exemplar's x axis goes from curve 0 to curve 1) or
 * perpendicular to it ("across": the gradient turned by -90 degrees, so that the exemplar's y
 * axis goes from curve 0 to curve 1 and its rows follow the curves, top row on curve 0). The field is sampled at pixel centres and interpolated bilinearly.
 */
#ifndef pvgDistortionField_h
#define pvgDistortionField_h

#include "PVGDistortedSynthesisModule.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace pvg
{
class PVGDISTORTEDSYNTHESIS_EXPORT DistortionField
{
public:
  virtual ~DistortionField();
  /// Output pixels per exemplar pixel at (x, y); positive.
  virtual double Scale(double x, double y) const = 0;
  /// Angle (radians) of the exemplar's x axis at (x, y).
  virtual double Angle(double x, double y) const = 0;
  /// An upper bound of Scale over the output (sets the alpha radius).
  virtual double MaxScale() const = 0;
};

/// The same scale and angle everywhere (scale 1, angle 0: no distortion).
class PVGDISTORTEDSYNTHESIS_EXPORT UniformField : public DistortionField
{
public:
  /// Throws pvg::InputError for a scale outside [0.05, 20] or a non-finite angle.
  explicit UniformField(double scale = 1.0, double angle = 0.0);
  double Scale(double, double) const override { return this->S; }
  double Angle(double, double) const override { return this->A; }
  double MaxScale() const override { return this->S; }

private:
  double S;
  double A;
};

/// Scale and angle sampled on a grid of pixel centres covering width x height output pixels.
class PVGDISTORTEDSYNTHESIS_EXPORT GridField : public DistortionField
{
public:
  /// `scale` and `angle` (radians) hold columns x rows samples, top row first; sample (i, j)
  /// stands at ((i + 0.5) width / columns, (j + 0.5) height / rows). Throws pvg::InputError for
  /// sizes that do not match, scales outside [0.05, 20], non-finite angles.
  GridField(int columns, int rows, double width, double height, std::vector<double> scale,
            std::vector<double> angle);
  double Scale(double x, double y) const override;
  double Angle(double x, double y) const override;
  double MaxScale() const override { return this->Max; }
  int Columns() const { return this->NX; }
  int Rows() const { return this->NY; }

private:
  void Weights(double x, double y, int& i0, int& j0, double& fx, double& fy) const;
  int NX, NY;
  double SX, SY, Max = 0.0;
  std::vector<double> S, C, Sn; // scale, cos, sin
};

using Curve = std::vector<std::array<double, 2>>;

/**
 * The curvy field of two curves over a width x height output. Throws pvg::InputError for a
 * curve of fewer than 2 points or of length zero, non-finite coordinates, curves that cross or
 * touch (naming the segments), a size of zero, a non-positive scale.
 */
PVGDISTORTEDSYNTHESIS_EXPORT std::unique_ptr<GridField> CurvyField(const Curve& first,
                                                                   const Curve& second, int width,
                                                                   int height, bool along,
                                                                   double scale = 1.0);

/**
 * The curvy field with the exemplar's rows pinned to the curves (the kiwi constraint, appendix
 * A.3, figure A.6): orientation "across", and the scale 1 / (|grad f| exemplarRows), so that the
 * exemplar's height spans the band between the curves wherever it is (clamped to [0.05, 20]).
 * `level` receives f per output pixel (below 0 beyond the first curve, above 1 beyond the
 * second): the exemplar level a patch there must come from (DistortedSynthesisOptions::
 * TargetLevel; the output is then the band between the curves).
 */
PVGDISTORTEDSYNTHESIS_EXPORT std::unique_ptr<GridField> PinnedCurvyField(
  const Curve& first, const Curve& second, int width, int height, int exemplarRows,
  std::vector<double>& level);

/// A CURVES.json file's content.
struct PVGDISTORTEDSYNTHESIS_EXPORT CurvesSpec
{
  std::array<Curve, 2> Curves;
  bool Along = false;
  double Scale = 1.0;
  bool PinnedRows = false; ///< "rows": "pinned"
};

/// Parses CURVES.json (as ParseCurves, plus "rows": "free" | "pinned").
PVGDISTORTEDSYNTHESIS_EXPORT CurvesSpec ParseCurvesSpec(const std::string& text,
                                                        const std::string& source);

/// The field of a CURVES.json: curvy, or pinned (then `level` is filled; see PinnedCurvyField).
PVGDISTORTEDSYNTHESIS_EXPORT std::unique_ptr<GridField> MakeCurvesField(
  const CurvesSpec& spec, const std::string& source, int width, int height, int exemplarRows,
  std::vector<double>& level);

/// The curvy field's scalar f (width x height, top row first) before differentiation.
PVGDISTORTEDSYNTHESIS_EXPORT std::vector<double> CurvyValue(const Curve& first,
                                                            const Curve& second, int width,
                                                            int height);

/**
 * CURVES.json (Documentation/formats.md): {"curves": [[[x, y], ...], [[x, y], ...]],
 * "orientation": "along"|"across", "scale": s, "rows": "free"|"pinned"}, orientation default
 * "across", scale default 1, rows default "free" (a pinned file refused here: it needs the
 * exemplar's height, MakeCurvesField).
 * `source` names the file in errors.
 */
PVGDISTORTEDSYNTHESIS_EXPORT std::unique_ptr<GridField> ParseCurvesJson(const std::string& text,
                                                                        const std::string& source,
                                                                        int width, int height);
/// The two curves of a CURVES.json text (checked as ParseCurvesJson checks them).
PVGDISTORTEDSYNTHESIS_EXPORT std::array<Curve, 2> ParseCurves(const std::string& text,
                                                              const std::string& source,
                                                              bool& along, double& scale);

/**
 * FIELD.json: {"scale": s, "angle": degrees} for a uniform field, or a grid:
 * {"size": [columns, rows], "scale": [columns x rows numbers] or s, "angle": [...] or degrees},
 * top row first, over the whole output. Scales in [0.05, 20].
 */
PVGDISTORTEDSYNTHESIS_EXPORT std::unique_ptr<DistortionField> ParseFieldJson(
  const std::string& text, const std::string& source, int width, int height);
}

#endif
