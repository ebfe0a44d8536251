// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgDistortionField.h"

#include "pvgError.h"
#include "pvgJsonValue.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pvg
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double MinScale = 0.05;
constexpr double MaxScaleLimit = 20.0;

void CheckScale(double s, const std::string& what)
{
  if (!(s >= MinScale && s <= MaxScaleLimit))
  {
    throw InputError(what + " must be a scale from 0.05 to 20 (got " + std::to_string(s) + ")");
  }
}

double Cross(const std::array<double, 2>& o, const std::array<double, 2>& a,
             const std::array<double, 2>& b)
{
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

bool OnSegment(const std::array<double, 2>& p, const std::array<double, 2>& a,
               const std::array<double, 2>& b)
{
  return std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0]) &&
    std::min(a[1], b[1]) <= p[1] && p[1] <= std::max(a[1], b[1]);
}

// Closed segments ab and cd share a point.
bool SegmentsMeet(const std::array<double, 2>& a, const std::array<double, 2>& b,
                  const std::array<double, 2>& c, const std::array<double, 2>& d)
{
  const double d1 = Cross(c, d, a), d2 = Cross(c, d, b), d3 = Cross(a, b, c), d4 = Cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
  {
    return true;
  }
  return (d1 == 0 && OnSegment(a, c, d)) || (d2 == 0 && OnSegment(b, c, d)) ||
    (d3 == 0 && OnSegment(c, a, b)) || (d4 == 0 && OnSegment(d, a, b));
}

// Distance from p to the polyline, and the nearest point on it.
double Distance(const Curve& curve, double px, double py, std::array<double, 2>& nearest)
{
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < curve.size(); ++k)
  {
    const double ax = curve[k][0], ay = curve[k][1];
    const double dx = curve[k + 1][0] - ax, dy = curve[k + 1][1] - ay;
    const double ll = dx * dx + dy * dy;
    double t = ll > 0.0 ? ((px - ax) * dx + (py - ay) * dy) / ll : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const double qx = ax + t * dx, qy = ay + t * dy;
    const double d = std::hypot(px - qx, py - qy);
    if (d < best)
    {
      best = d;
      nearest = { qx, qy };
    }
  }
  return best;
}

bool Crosses(const Curve& curve, const std::array<double, 2>& a, const std::array<double, 2>& b)
{
  for (std::size_t k = 0; k + 1 < curve.size(); ++k)
  {
    if (SegmentsMeet(a, b, curve[k], curve[k + 1]))
    {
      return true;
    }
  }
  return false;
}

void CheckCurves(const Curve& first, const Curve& second)
{
  const Curve* curves[2] = { &first, &second };
  for (int c = 0; c < 2; ++c)
  {
    const Curve& curve = *curves[c];
    const std::string name = c == 0 ? "the first curve" : "the second curve";
    if (curve.size() < 2)
    {
      throw InputError(name + " needs at least 2 points");
    }
    double length = 0.0;
    for (std::size_t k = 0; k < curve.size(); ++k)
    {
      if (!std::isfinite(curve[k][0]) || !std::isfinite(curve[k][1]))
      {
        throw InputError(name + " has a coordinate that is not a finite number");
      }
      if (k > 0)
      {
        length += std::hypot(curve[k][0] - curve[k - 1][0], curve[k][1] - curve[k - 1][1]);
      }
    }
    if (!(length > 0.0))
    {
      throw InputError(name + " has length zero");
    }
  }
  for (std::size_t i = 0; i + 1 < first.size(); ++i)
  {
    for (std::size_t j = 0; j + 1 < second.size(); ++j)
    {
      if (SegmentsMeet(first[i], first[i + 1], second[j], second[j + 1]))
      {
        throw InputError("the curves cross (segment " + std::to_string(i + 1) +
                         " of the first meets segment " + std::to_string(j + 1) +
                         " of the second)");
      }
    }
  }
}
}

DistortionField::~DistortionField() = default;

UniformField::UniformField(double scale, double angle)
  : S(scale)
  , A(angle)
{
  CheckScale(scale, "the field's scale");
  if (!std::isfinite(angle))
  {
    throw InputError("the field's angle must be a finite number");
  }
}

GridField::GridField(int columns, int rows, double width, double height,
                     std::vector<double> scale, std::vector<double> angle)
  : NX(columns)
  , NY(rows)
  , SX(columns / width)
  , SY(rows / height)
  , S(std::move(scale))
{
  if (columns <= 0 || rows <= 0 || !(width > 0.0) || !(height > 0.0))
  {
    throw InputError("a field grid needs a positive size");
  }
  const std::size_t n = static_cast<std::size_t>(columns) * rows;
  if (this->S.size() != n || angle.size() != n)
  {
    throw InputError("a field grid of " + std::to_string(columns) + "x" + std::to_string(rows) +
                     " needs " + std::to_string(n) + " scales and angles");
  }
  this->C.resize(n);
  this->Sn.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    CheckScale(this->S[i], "the field's scale at sample " + std::to_string(i));
    if (!std::isfinite(angle[i]))
    {
      throw InputError("the field's angle at sample " + std::to_string(i) + " is not finite");
    }
    this->C[i] = std::cos(angle[i]);
    this->Sn[i] = std::sin(angle[i]);
    this->Max = std::max(this->Max, this->S[i]);
  }
}

void GridField::Weights(double x, double y, int& i0, int& j0, double& fx, double& fy) const
{
  const double gx = std::clamp(x * this->SX - 0.5, 0.0, this->NX - 1.0);
  const double gy = std::clamp(y * this->SY - 0.5, 0.0, this->NY - 1.0);
  i0 = std::min(static_cast<int>(gx), std::max(this->NX - 2, 0));
  j0 = std::min(static_cast<int>(gy), std::max(this->NY - 2, 0));
  fx = this->NX > 1 ? gx - i0 : 0.0;
  fy = this->NY > 1 ? gy - j0 : 0.0;
}

namespace
{
double Bilinear(const std::vector<double>& v, int nx, int ny, int i0, int j0, double fx, double fy)
{
  const int i1 = std::min(i0 + 1, nx - 1), j1 = std::min(j0 + 1, ny - 1);
  const double a = v[static_cast<std::size_t>(j0) * nx + i0], b = v[static_cast<std::size_t>(j0) * nx + i1];
  const double c = v[static_cast<std::size_t>(j1) * nx + i0], d = v[static_cast<std::size_t>(j1) * nx + i1];
  return (1 - fy) * ((1 - fx) * a + fx * b) + fy * ((1 - fx) * c + fx * d);
}
}

double GridField::Scale(double x, double y) const
{
  int i0, j0;
  double fx, fy;
  this->Weights(x, y, i0, j0, fx, fy);
  return Bilinear(this->S, this->NX, this->NY, i0, j0, fx, fy);
}

double GridField::Angle(double x, double y) const
{
  int i0, j0;
  double fx, fy;
  this->Weights(x, y, i0, j0, fx, fy);
  // Interpolating the unit vector keeps angles near +-pi apart from averaging to 0.
  return std::atan2(Bilinear(this->Sn, this->NX, this->NY, i0, j0, fx, fy),
                    Bilinear(this->C, this->NX, this->NY, i0, j0, fx, fy));
}

std::vector<double> CurvyValue(const Curve& first, const Curve& second, int width, int height)
{
  if (width <= 0 || height <= 0)
  {
    throw InputError("the output size must be positive");
  }
  CheckCurves(first, second);
  std::vector<double> f(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      const double px = x + 0.5, py = y + 0.5;
      std::array<double, 2> q0, q1;
      double d0 = Distance(first, px, py, q0);
      double d1 = Distance(second, px, py, q1);
      const std::array<double, 2> p{ px, py };
      if (d0 > 0.0 && Crosses(first, p, q1))
      {
        d0 = -d0; // beyond the first curve
      }
      else if (d1 > 0.0 && Crosses(second, p, q0))
      {
        d1 = -d1; // beyond the second curve
      }
      f[static_cast<std::size_t>(y) * width + x] = d0 / (d0 + d1);
    }
  }
  return f;
}

namespace
{
// The curvy field; exemplarRows > 0: pinned (scale 1 / (|grad f| rows), f returned in `level`).
std::unique_ptr<GridField> MakeCurvy(const Curve& first, const Curve& second, int width,
                                     int height, bool along, double scale, int exemplarRows,
                                     std::vector<double>* level)
{
  if (!(scale > 0.0))
  {
    throw InputError("the curves' scale must be positive");
  }
  CheckScale(scale, "the curves' scale");
  const std::vector<double> f = CurvyValue(first, second, width, height);
  const std::size_t n = f.size();
  std::vector<double> inverse(n), angle(n), band;
  auto at = [&](int x, int y) { return f[static_cast<std::size_t>(y) * width + x]; };
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      // Central differences, one-sided at the border.
      const int xa = std::max(x - 1, 0), xb = std::min(x + 1, width - 1);
      const int ya = std::max(y - 1, 0), yb = std::min(y + 1, height - 1);
      const double gx = xb > xa ? (at(xb, y) - at(xa, y)) / (xb - xa) : 0.0;
      const double gy = yb > ya ? (at(x, yb) - at(x, ya)) / (yb - ya) : 0.0;
      const double g = std::hypot(gx, gy);
      const std::size_t i = static_cast<std::size_t>(y) * width + x;
      inverse[i] = g > 0.0 ? 1.0 / g : std::numeric_limits<double>::infinity();
      angle[i] = std::atan2(gy, gx) - (along ? 0.0 : 0.5 * Pi);
      if (f[i] >= 0.0 && f[i] <= 1.0 && std::isfinite(inverse[i]))
      {
        band.push_back(inverse[i]);
      }
    }
  }
  if (band.empty())
  {
    throw InputError("the curves leave no band between them inside the output");
  }
  std::nth_element(band.begin(), band.begin() + band.size() / 2, band.end());
  const double median = band[band.size() / 2];
  std::vector<double> s(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double relative = std::isfinite(inverse[i]) ? inverse[i] / median : 4.0;
    if (exemplarRows > 0)
    {
      // Pinned: one exemplar row per 1/rows of f, so that the band holds the exemplar's height.
      s[i] = std::clamp(median * std::clamp(relative, 0.25, 4.0) / exemplarRows, MinScale,
                        MaxScaleLimit);
    }
    else
    {
      s[i] = std::clamp(scale * std::clamp(relative, 0.25, 4.0), MinScale, MaxScaleLimit);
    }
  }
  if (level)
  {
    level->resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      (*level)[i] = f[i]; // beyond the curves below 0 or above 1
    }
  }
  return std::make_unique<GridField>(width, height, width, height, std::move(s),
                                     std::move(angle));
}
}

std::unique_ptr<GridField> CurvyField(const Curve& first, const Curve& second, int width,
                                      int height, bool along, double scale)
{
  return MakeCurvy(first, second, width, height, along, scale, 0, nullptr);
}

std::unique_ptr<GridField> PinnedCurvyField(const Curve& first, const Curve& second, int width,
                                            int height, int exemplarRows,
                                            std::vector<double>& level)
{
  if (exemplarRows <= 0)
  {
    throw InputError("pinned rows need an exemplar of at least one row");
  }
  return MakeCurvy(first, second, width, height, false, 1.0, exemplarRows, &level);
}

std::array<Curve, 2> ParseCurves(const std::string& text, const std::string& source, bool& along,
                                 double& scale)
{
  const CurvesSpec spec = ParseCurvesSpec(text, source);
  along = spec.Along;
  scale = spec.Scale;
  return spec.Curves;
}

CurvesSpec ParseCurvesSpec(const std::string& text, const std::string& source)
{
  CurvesSpec spec;
  bool& along = spec.Along;
  double& scale = spec.Scale;
  const nlohmann::json doc = ParseJson(text, source);
  if (!doc.is_object() || !doc.contains("curves"))
  {
    throw InputError(source + ": needs an object with \"curves\": [[[x, y], ...], [[x, y], ...]]");
  }
  const nlohmann::json& curves = doc["curves"];
  if (!curves.is_array() || curves.size() != 2)
  {
    throw InputError(source + ": field 'curves' must hold exactly two curves");
  }
  std::array<Curve, 2>& result = spec.Curves;
  for (int c = 0; c < 2; ++c)
  {
    if (!curves[c].is_array())
    {
      throw InputError(source + ": field 'curves[" + std::to_string(c) +
                       "]' must be a list of [x, y] points");
    }
    for (std::size_t k = 0; k < curves[c].size(); ++k)
    {
      const nlohmann::json& point = curves[c][k];
      const std::string field = "curves[" + std::to_string(c) + "][" + std::to_string(k) + "]";
      if (!point.is_array() || point.size() != 2)
      {
        throw InputError(source + ": field '" + field + "' must be a point [x, y]");
      }
      result[c].push_back({ JsonReal(point[0], source, field, 1e6),
                            JsonReal(point[1], source, field, 1e6) });
    }
  }
  along = false;
  if (doc.contains("orientation"))
  {
    const nlohmann::json& o = doc["orientation"];
    if (!o.is_string() || (o != "along" && o != "across"))
    {
      throw InputError(source + ": field 'orientation' must be \"along\" or \"across\"");
    }
    along = o == "along";
  }
  scale = doc.contains("scale") ? JsonReal(doc["scale"], source, "scale", 1e6) : 1.0;
  if (!(scale >= MinScale && scale <= MaxScaleLimit))
  {
    throw InputError(source + ": field 'scale' must be from 0.05 to 20");
  }
  if (doc.contains("rows"))
  {
    const nlohmann::json& r = doc["rows"];
    if (!r.is_string() || (r != "free" && r != "pinned"))
    {
      throw InputError(source + ": field 'rows' must be \"free\" or \"pinned\"");
    }
    spec.PinnedRows = r == "pinned";
    if (spec.PinnedRows && (along || doc.contains("scale")))
    {
      throw InputError(source + ": \"rows\": \"pinned\" sets the scale and orientation itself "
                                "(no 'scale', orientation \"across\")");
    }
  }
  try
  {
    CheckCurves(result[0], result[1]);
  }
  catch (const InputError& error)
  {
    throw InputError(source + ": " + error.what());
  }
  return spec;
}

std::unique_ptr<GridField> MakeCurvesField(const CurvesSpec& spec, const std::string& source,
                                           int width, int height, int exemplarRows,
                                           std::vector<double>& level)
{
  try
  {
    if (spec.PinnedRows)
    {
      return PinnedCurvyField(spec.Curves[0], spec.Curves[1], width, height, exemplarRows, level);
    }
    level.clear();
    return CurvyField(spec.Curves[0], spec.Curves[1], width, height, spec.Along, spec.Scale);
  }
  catch (const InputError& error)
  {
    throw InputError(source + ": " + error.what());
  }
}

std::unique_ptr<GridField> ParseCurvesJson(const std::string& text, const std::string& source,
                                           int width, int height)
{
  const CurvesSpec spec = ParseCurvesSpec(text, source);
  if (spec.PinnedRows)
  {
    throw InputError(source + ": \"rows\": \"pinned\" needs the exemplar (pvg synthesize)");
  }
  try
  {
    return CurvyField(spec.Curves[0], spec.Curves[1], width, height, spec.Along, spec.Scale);
  }
  catch (const InputError& error)
  {
    throw InputError(source + ": " + error.what());
  }
}

std::unique_ptr<DistortionField> ParseFieldJson(const std::string& text,
                                                const std::string& source, int width, int height)
{
  const nlohmann::json doc = ParseJson(text, source);
  if (!doc.is_object() || !doc.contains("scale"))
  {
    throw InputError(source + ": needs an object with \"scale\" (and \"angle\" in degrees)");
  }
  const nlohmann::json& scale = doc["scale"];
  const nlohmann::json angle = doc.contains("angle") ? doc["angle"] : nlohmann::json(0.0);
  auto checkScale = [&](double s, const std::string& field) {
    if (!(s >= MinScale && s <= MaxScaleLimit))
    {
      throw InputError(source + ": field '" + field + "' must be a scale from 0.05 to 20 (got " +
                       std::to_string(s) + ")");
    }
    return s;
  };
  if (!doc.contains("size"))
  {
    if (!scale.is_number() || !angle.is_number())
    {
      throw InputError(source + ": a field without \"size\" needs one number for 'scale' and "
                                "one for 'angle'");
    }
    return std::make_unique<UniformField>(checkScale(JsonReal(scale, source, "scale"), "scale"),
                                          JsonReal(angle, source, "angle", 1e6) * Pi / 180.0);
  }
  const nlohmann::json& size = doc["size"];
  if (!size.is_array() || size.size() != 2)
  {
    throw InputError(source + ": field 'size' must be [columns, rows]");
  }
  const int columns = static_cast<int>(JsonInteger(size[0], source, "size[0]", 1, 4096));
  const int rows = static_cast<int>(JsonInteger(size[1], source, "size[1]", 1, 4096));
  const std::size_t n = static_cast<std::size_t>(columns) * rows;
  auto samples = [&](const nlohmann::json& value, const std::string& field, bool isScale) {
    std::vector<double> out;
    if (value.is_number())
    {
      const double v = JsonReal(value, source, field, 1e6);
      out.assign(n, isScale ? checkScale(v, field) : v * Pi / 180.0);
      return out;
    }
    if (!value.is_array() || value.size() != n)
    {
      throw InputError(source + ": field '" + field + "' must be a number or " +
                       std::to_string(n) + " numbers (columns x rows)");
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::string name = field + "[" + std::to_string(i) + "]";
      const double v = JsonReal(value[i], source, name, 1e6);
      out.push_back(isScale ? checkScale(v, name) : v * Pi / 180.0);
    }
    return out;
  };
  std::vector<double> s = samples(scale, "scale", true);
  std::vector<double> a = samples(angle, "angle", false);
  return std::make_unique<GridField>(columns, rows, width, height, std::move(s), std::move(a));
}
}
