#include "vtkISRSurfaceProbe.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
using Vec = std::array<double, 3>;

Vec Sub(const Vec& a, const Vec& b)
{
  return { { a[0] - b[0], a[1] - b[1], a[2] - b[2] } };
}

double Dot(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vec VertexAt(const float* positions, std::uint32_t vertex)
{
  const float* p = positions + 3 * static_cast<std::uint64_t>(vertex);
  return { { p[0], p[1], p[2] } };
}

/// The parameter in [0, 1] of the point of segment from-to nearest p (0 for a zero-length one).
double SegmentParameter(const Vec& from, const Vec& to, const Vec& p)
{
  const Vec d = Sub(to, from);
  const double length2 = Dot(d, d);
  return length2 > 0 ? std::clamp(Dot(Sub(p, from), d) / length2, 0.0, 1.0) : 0.0;
}

/// A degenerate triangle (its vertices on a line or a point) is its three sides: the weights of
/// the nearest point of the nearest side.
Vec NearestWeightsOnSides(const Vec& a, const Vec& b, const Vec& c, const Vec& p)
{
  const Vec corners[3] = { a, b, c };
  Vec best{ { 1, 0, 0 } };
  double best2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i)
  {
    const int j = (i + 1) % 3;
    const double t = SegmentParameter(corners[i], corners[j], p);
    Vec q{};
    for (int k = 0; k < 3; ++k)
      q[k] = (1 - t) * corners[i][k] + t * corners[j][k];
    const Vec d = Sub(q, p);
    if (Dot(d, d) < best2)
    {
      best2 = Dot(d, d);
      best = { { 0, 0, 0 } };
      best[i] = 1 - t;
      best[j] = t;
    }
  }
  return best;
}

/// Barycentric weights of the point of triangle abc nearest p, by the Voronoi region of p
/// (vertex, edge or face); a degenerate triangle falls to its sides.
Vec NearestWeights(const Vec& a, const Vec& b, const Vec& c, const Vec& p)
{
  const Vec ab = Sub(b, a), ac = Sub(c, a), ap = Sub(p, a);
  // Degenerate when the area is negligible against the sides' lengths: the region formulas
  // below would divide by (nearly) zero.
  const Vec normal{ { ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2],
    ab[0] * ac[1] - ab[1] * ac[0] } };
  if (!(Dot(normal, normal) > 1e-12 * Dot(ab, ab) * Dot(ac, ac)))
    return NearestWeightsOnSides(a, b, c, p);
  const double d1 = Dot(ab, ap), d2 = Dot(ac, ap);
  if (d1 <= 0 && d2 <= 0)
    return { { 1, 0, 0 } };
  const Vec bp = Sub(p, b);
  const double d3 = Dot(ab, bp), d4 = Dot(ac, bp);
  if (d3 >= 0 && d4 <= d3)
    return { { 0, 1, 0 } };
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    const double t = d1 / (d1 - d3);
    return { { 1 - t, t, 0 } };
  }
  const Vec cp = Sub(p, c);
  const double d5 = Dot(ab, cp), d6 = Dot(ac, cp);
  if (d6 >= 0 && d5 <= d6)
    return { { 0, 0, 1 } };
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    const double t = d2 / (d2 - d6);
    return { { 1 - t, 0, t } };
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return { { 0, 1 - t, t } };
  }
  const double denominator = va + vb + vc;
  const double v = vb / denominator, w = vc / denominator;
  return { { 1 - v - w, v, w } };
}

vtkISRSurfaceProbe::Sample MakeSample(const float* positions, const std::uint32_t* indices,
  std::uint64_t triangle, const Vec& point, double* distance2 = nullptr)
{
  vtkISRSurfaceProbe::Sample sample;
  const std::uint32_t* t = indices + 3 * triangle;
  const Vec a = VertexAt(positions, t[0]), b = VertexAt(positions, t[1]), c = VertexAt(positions, t[2]);
  sample.Found = true;
  sample.Triangle = triangle;
  sample.Vertices = { { t[0], t[1], t[2] } };
  sample.Weights = NearestWeights(a, b, c, point);
  for (int i = 0; i < 3; ++i)
    sample.Position[i] = sample.Weights[0] * a[i] + sample.Weights[1] * b[i] + sample.Weights[2] * c[i];
  const Vec d = Sub(sample.Position, point);
  const double d2 = Dot(d, d);
  sample.Distance = std::sqrt(d2);
  if (distance2)
    *distance2 = d2;
  return sample;
}
}

namespace vtkISRSurfaceProbe
{
Sample Nearest(const float* positions, const std::uint32_t* indices, std::uint64_t triangleCount,
  const std::array<double, 3>& point)
{
  Sample best;
  double best2 = std::numeric_limits<double>::infinity();
  // The box test in floats relative to the point, branch-free: most triangles end here, so it is
  // what a scan costs. A triangle whose box is nearer than the best so far is measured exactly.
  const float px = static_cast<float>(point[0]), py = static_cast<float>(point[1]),
              pz = static_cast<float>(point[2]);
  float bound2 = std::numeric_limits<float>::infinity();
  const double slack = 4.0 * std::numeric_limits<float>::epsilon() *
                       std::max({ std::fabs(point[0]), std::fabs(point[1]), std::fabs(point[2]), 1e-30 });
  for (std::uint64_t k = 0; k < triangleCount; ++k)
  {
    const std::uint32_t* t = indices + 3 * k;
    const float* a = positions + 3 * static_cast<std::uint64_t>(t[0]);
    const float* b = positions + 3 * static_cast<std::uint64_t>(t[1]);
    const float* c = positions + 3 * static_cast<std::uint64_t>(t[2]);
    const float q[3] = { px, py, pz };
    float d2 = 0.0f;
    for (int i = 0; i < 3; ++i)
    {
      const float lo = std::min(a[i], std::min(b[i], c[i])), hi = std::max(a[i], std::max(b[i], c[i]));
      const float d = std::max(0.0f, std::max(lo - q[i], q[i] - hi));
      d2 += d * d;
    }
    if (d2 > bound2)
      continue;
    double exact2 = 0;
    const Sample candidate = MakeSample(positions, indices, k, point, &exact2);
    if (exact2 < best2)
    {
      best2 = exact2;
      best = candidate;
      // The float box distance may round above the exact one (the point rounded to floats, by
      // up to half a unit in the last place of its largest coordinate): the bound has a margin.
      const double bound = std::sqrt(exact2) + slack;
      bound2 = static_cast<float>(bound * bound * (1.0 + 1e-6));
    }
  }
  return best;
}

Sample OnTriangle(const float* positions, const std::uint32_t* indices, std::uint64_t triangle,
  const std::array<double, 3>& point)
{
  return MakeSample(positions, indices, triangle, point);
}

double Interpolate(const float* values, const Sample& sample)
{
  if (!sample.Found)
    return std::numeric_limits<double>::quiet_NaN();
  double value = 0;
  for (int i = 0; i < 3; ++i)
    value += sample.Weights[i] * values[sample.Vertices[i]];
  return value;
}
}
