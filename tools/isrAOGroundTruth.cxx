#include "isrAOGroundTruth.h"

#include "vtkISRRandom.h"

#include "vtkBoundingBox.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkTriangleFilter.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace
{
constexpr double Pi = 3.14159265358979323846;

using Vector = std::array<double, 3>;

Vector Cross(const Vector& a, const Vector& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

Vector Normalized(const Vector& v)
{
  const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return { v[0] / length, v[1] / length, v[2] / length };
}

/// Shirley and Chiu's concentric map of the unit square onto the unit disk (area-preserving, so
/// strata of the square stay strata of the disk).
std::array<double, 2> ConcentricDisk(double u, double v)
{
  const double a = 2.0 * u - 1.0, b = 2.0 * v - 1.0;
  if (a == 0.0 && b == 0.0)
    return { 0.0, 0.0 };
  double r, phi;
  if (std::abs(a) > std::abs(b))
  {
    r = a;
    phi = (Pi / 4.0) * (b / a);
  }
  else
  {
    r = b;
    phi = (Pi / 2.0) - (Pi / 4.0) * (a / b);
  }
  return { r * std::cos(phi), r * std::sin(phi) };
}

/// World position of a window point (x, y in [-1, 1], z the depth in [0, 1]).
Vector Unproject(vtkMatrix4x4* inverse, double x, double y, double depth)
{
  const double in[4] = { x, y, 2.0 * depth - 1.0, 1.0 };
  double out[4];
  inverse->MultiplyPoint(in, out);
  return { out[0] / out[3], out[1] / out[3], out[2] / out[3] };
}
}

struct isrAOGroundTruth::Device
{
  RTCDevice Handle = nullptr;
  RTCScene Scene = nullptr;
  ~Device()
  {
    if (this->Scene)
      rtcReleaseScene(this->Scene);
    if (this->Handle)
      rtcReleaseDevice(this->Handle);
  }
};

isrAOGroundTruth::isrAOGroundTruth(const std::vector<vtkPolyData*>& meshes)
  : Embree(new Device)
{
  vtkBoundingBox box;
  for (vtkPolyData* mesh : meshes)
    if (mesh && mesh->GetNumberOfPoints() > 0)
      box.AddBounds(mesh->GetBounds());
  if (box.IsValid())
    box.GetCenter(this->Origin.data());
  this->Embree->Handle = rtcNewDevice(nullptr);
  if (!this->Embree->Handle)
    throw std::runtime_error(
      "Embree: cannot create a device (" + std::to_string(rtcGetDeviceError(nullptr)) + ")");
  this->Embree->Scene = rtcNewScene(this->Embree->Handle);
  rtcSetSceneBuildQuality(this->Embree->Scene, RTC_BUILD_QUALITY_HIGH);
  for (vtkPolyData* mesh : meshes)
  {
    if (!mesh || mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips() == 0)
      continue;
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(mesh);
    triangles->PassLinesOff();
    triangles->PassVertsOff();
    triangles->Update();
    vtkPolyData* surface = triangles->GetOutput();
    const vtkIdType pointCount = surface->GetNumberOfPoints(), triangleCount = surface->GetNumberOfPolys();
    if (triangleCount == 0)
      continue;
    RTCGeometry geometry = rtcNewGeometry(this->Embree->Handle, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), pointCount));
    for (vtkIdType i = 0; i < pointCount; ++i)
    {
      double p[3];
      surface->GetPoint(i, p);
      for (int k = 0; k < 3; ++k)
        vertices[3 * i + k] = static_cast<float>(p[k] - this->Origin[k]);
    }
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangleCount));
    vtkCellArray* polys = surface->GetPolys();
    vtkIdType t = 0;
    polys->InitTraversal();
    vtkIdType size;
    const vtkIdType* ids;
    while (polys->GetNextCell(size, ids))
    {
      for (int k = 0; k < 3; ++k)
        indices[3 * t + k] = static_cast<unsigned>(ids[k]);
      ++t;
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(this->Embree->Scene, geometry);
    rtcReleaseGeometry(geometry);
    this->Triangles += static_cast<std::size_t>(triangleCount);
  }
  rtcCommitScene(this->Embree->Scene);
}

isrAOGroundTruth::~isrAOGroundTruth() = default;

isrAOGroundTruth::Hit isrAOGroundTruth::Trace(const Vector& origin, const Vector& direction) const
{
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit query{};
  query.ray.org_x = static_cast<float>(origin[0] - this->Origin[0]);
  query.ray.org_y = static_cast<float>(origin[1] - this->Origin[1]);
  query.ray.org_z = static_cast<float>(origin[2] - this->Origin[2]);
  query.ray.dir_x = static_cast<float>(direction[0]);
  query.ray.dir_y = static_cast<float>(direction[1]);
  query.ray.dir_z = static_cast<float>(direction[2]);
  query.ray.tnear = 0.0f;
  query.ray.tfar = std::numeric_limits<float>::infinity();
  query.ray.mask = ~0u;
  query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(this->Embree->Scene, &context, &query);
  Hit hit;
  if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID)
    return hit;
  hit.Found = true;
  hit.Distance = query.ray.tfar;
  Vector normal = Normalized({ query.hit.Ng_x, query.hit.Ng_y, query.hit.Ng_z });
  if (normal[0] * direction[0] + normal[1] * direction[1] + normal[2] * direction[2] > 0.0)
    normal = { -normal[0], -normal[1], -normal[2] };
  hit.Normal = normal;
  return hit;
}

double isrAOGroundTruth::Visibility(
  const Vector& point, const Vector& normal, double radius, int rays, std::uint64_t seed) const
{
  const int side = std::max(1, static_cast<int>(std::lround(std::sqrt(static_cast<double>(rays)))));
  // A tangent frame about the normal (any one: the strata are jittered anyway).
  const Vector helper = std::abs(normal[0]) < 0.9 ? Vector{ 1, 0, 0 } : Vector{ 0, 1, 0 };
  const Vector tangent = Normalized(Cross(helper, normal));
  const Vector bitangent = Cross(normal, tangent);
  const double lift = 1e-3 * radius;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  vtkISRRandom random{ seed };
  int open = 0;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
    {
      const auto disk = ConcentricDisk((i + random.Uniform(0, 1)) / side, (j + random.Uniform(0, 1)) / side);
      const double up = std::sqrt(std::max(0.0, 1.0 - disk[0] * disk[0] - disk[1] * disk[1]));
      RTCRay ray{};
      float* org[3] = { &ray.org_x, &ray.org_y, &ray.org_z };
      float* dir[3] = { &ray.dir_x, &ray.dir_y, &ray.dir_z };
      for (int k = 0; k < 3; ++k)
      {
        *org[k] = static_cast<float>(point[k] + lift * normal[k] - this->Origin[k]);
        *dir[k] = static_cast<float>(disk[0] * tangent[k] + disk[1] * bitangent[k] + up * normal[k]);
      }
      ray.tnear = 0.0f;
      ray.tfar = static_cast<float>(radius);
      ray.mask = ~0u;
      rtcOccluded1(this->Embree->Scene, &context, &ray);
      if (ray.tfar >= 0.0f) // Embree sets tfar to -inf when the ray is blocked
        ++open;
    }
  return static_cast<double>(open) / (side * side);
}

std::vector<float> isrAOGroundTruth::Frame(
  vtkRenderer* renderer, double radius, int rays, double tolerance) const
{
  int width, height, x0, y0;
  renderer->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
  std::vector<float> depth(static_cast<std::size_t>(width) * height);
  renderer->GetRenderWindow()->GetZbufferData(x0, y0, x0 + width - 1, y0 + height - 1, depth.data());
  vtkNew<vtkMatrix4x4> inverse;
  inverse->DeepCopy(renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    renderer->GetTiledAspectRatio(), -1, 1));
  inverse->Invert();
  std::vector<float> ao(depth.size(), std::numeric_limits<float>::quiet_NaN());
  vtkSMPTools::For(0, height,
    [&](vtkIdType firstRow, vtkIdType endRow)
    {
      for (vtkIdType row = firstRow; row < endRow; ++row)
        for (int column = 0; column < width; ++column)
        {
          const std::size_t index = static_cast<std::size_t>(row) * width + column;
          if (depth[index] >= 1.0f)
            continue;
          const double x = 2.0 * (column + 0.5) / width - 1.0, y = 2.0 * (row + 0.5) / height - 1.0;
          const Vector surface = Unproject(inverse, x, y, depth[index]);
          const Vector nearPoint = Unproject(inverse, x, y, 0.0);
          const Vector toSurface = { surface[0] - nearPoint[0], surface[1] - nearPoint[1],
            surface[2] - nearPoint[2] };
          const double distance = std::sqrt(
            toSurface[0] * toSurface[0] + toSurface[1] * toSurface[1] + toSurface[2] * toSurface[2]);
          const Vector direction = Normalized(toSurface);
          const Hit hit = this->Trace(nearPoint, direction);
          if (!hit.Found || std::abs(hit.Distance - distance) > tolerance * radius)
            continue;
          // The ray's point: the depth buffer's within its precision, without its quantization
          // (which could put the point under the surface).
          const Vector onSurface = { nearPoint[0] + hit.Distance * direction[0],
            nearPoint[1] + hit.Distance * direction[1], nearPoint[2] + hit.Distance * direction[2] };
          ao[index] = static_cast<float>(this->Visibility(onSurface, hit.Normal, radius, rays, index + 1));
        }
    });
  return ao;
}

double isrCreaseVisibility(double distance, double radius)
{
  const double s = distance / radius;
  if (s >= 1.0)
    return 1.0;
  return 1.0 - (std::acos(s) - s * std::sqrt(1.0 - s * s)) / Pi;
}

std::vector<float> isrDarkening(const std::vector<float>& truth, const std::vector<unsigned char>& plainRGB,
  const std::vector<unsigned char>& passRGB)
{
  std::vector<float> darkening(truth.size(), std::numeric_limits<float>::quiet_NaN());
  if (plainRGB.size() != 3 * truth.size() || passRGB.size() != plainRGB.size())
    throw std::invalid_argument("isrDarkening: frames of different sizes");
  for (std::size_t i = 0; i < truth.size(); ++i)
  {
    const double plain = plainRGB[3 * i] + plainRGB[3 * i + 1] + plainRGB[3 * i + 2];
    const double pass = passRGB[3 * i] + passRGB[3 * i + 1] + passRGB[3 * i + 2];
    if (std::isnan(truth[i]) || plain < 3 * 16.0) // too dark to divide by (8-bit quantisation)
      continue;
    darkening[i] = static_cast<float>(std::min(pass / plain, 1.5));
  }
  return darkening;
}

isrAOAgreement isrCompareWithTruth(const std::vector<float>& truth,
  const std::vector<unsigned char>& plainRGB, const std::vector<unsigned char>& passRGB)
{
  const std::vector<float> darkening = isrDarkening(truth, plainRGB, passRGB);
  isrAOAgreement result;
  double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, halo = 0, haloCount = 0;
  for (std::size_t i = 0; i < truth.size(); ++i)
  {
    if (std::isnan(darkening[i]))
      continue;
    const double x = truth[i], y = darkening[i];
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    syy += y * y;
    sxy += x * y;
    if (x > 0.95)
    {
      halo += 1.0 - y;
      haloCount += 1;
    }
  }
  result.Pixels = static_cast<std::size_t>(n);
  if (n < 2)
    return result;
  const double covariance = sxy - sx * sy / n, varianceX = sxx - sx * sx / n, varianceY = syy - sy * sy / n;
  result.Pearson = varianceX > 0 && varianceY > 0 ? covariance / std::sqrt(varianceX * varianceY) : 0.0;
  result.StrengthA = varianceX > 0 ? covariance / varianceX : 0.0;
  result.Intercept = (sy - result.StrengthA * sx) / n;
  double residual = 0;
  for (std::size_t i = 0; i < truth.size(); ++i)
    if (!std::isnan(darkening[i]))
      residual += std::abs(darkening[i] - (result.StrengthA * truth[i] + result.Intercept));
  result.ResidualAO = residual / n / std::max(result.StrengthA, 1e-2);
  result.Halo = haloCount > 0 ? halo / haloCount : 0.0;
  return result;
}
