/**
 * @brief   Ray-traced ambient occlusion: the reference that screen-space estimators are measured
 *          against (`isr bench ao`, TestAOGroundTruth).
 *
 * Definition: AO(p, n) is the cosine-weighted fraction of the hemisphere about n from which a ray
 * leaving p meets no triangle within the world radius R (1: nothing near, 0: buried). That is
 * what an SSAO pass approximates when it darkens the lit colour by its factor, so a pass's
 * darkening (its frame over the plain frame) is compared with it pixel by pixel.
 *
 * Estimator: `rays` directions per point, stratified (a jittered sqrt(rays) x sqrt(rays) grid of
 * the unit square, mapped concentrically onto the disk and lifted to the hemisphere: Malley's
 * method, which gives cosine-weighted directions), so flat surfaces give exactly 1 and the error
 * falls faster than with independent rays. Seeds are fixed: results are deterministic.
 *
 * Precision: Embree intersects in single precision, so vertices are stored relative to the
 * centre of the meshes' bounds (in double before conversion), and every query is shifted the
 * same way: a model in millimetres far from the origin is traced as well as one at the origin.
 * Rays start at p moved off the surface along n by a thousandth of R (R-relative, so the same
 * at every scale).
 */
#ifndef isrAOGroundTruth_h
#define isrAOGroundTruth_h

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

class vtkPolyData;
class vtkRenderer;

class isrAOGroundTruth
{
public:
  /// Polygons and triangle strips of every mesh (triangulated); lines and vertices do not occlude.
  explicit isrAOGroundTruth(const std::vector<vtkPolyData*>& meshes);
  ~isrAOGroundTruth();
  isrAOGroundTruth(const isrAOGroundTruth&) = delete;
  isrAOGroundTruth& operator=(const isrAOGroundTruth&) = delete;

  struct Hit
  {
    bool Found = false;
    double Distance = 0.0;
    std::array<double, 3> Normal{}; ///< unit geometric normal, facing the ray's origin
  };
  /// The first surface along the ray (direction need not be unit; Distance is in its units).
  Hit Trace(const std::array<double, 3>& origin, const std::array<double, 3>& direction) const;

  /// AO(p, n) as defined above; n must be unit. `seed` picks the jitter of the strata.
  double Visibility(const std::array<double, 3>& point, const std::array<double, 3>& normal, double radius,
    int rays, std::uint64_t seed = 1) const;

  /**
   * AO of every pixel of the renderer's last frame: the window's depth buffer (unprojected with
   * the active camera, parallel or perspective) says where the surface is; a ray through the
   * pixel's centre finds the triangle there, whose normal is used, and the point where it meets
   * it (the depth buffer's point without its quantization, which could put it under the surface).
   * NaN where the pixel shows background, or where that ray
   * hits a surface more than `tolerance` (of R) away from the depth buffer's point (a pixel the
   * rasteriser and the ray disagree on, at silhouettes). Rows bottom to top, as OpenGL reads them.
   */
  std::vector<float> Frame(vtkRenderer* renderer, double radius, int rays, double tolerance = 0.05) const;

  /// Triangles traced (a scene without any has nothing to measure).
  std::size_t GetNumberOfTriangles() const { return this->Triangles; }

private:
  struct Device;
  std::unique_ptr<Device> Embree;
  std::array<double, 3> Origin{};
  std::size_t Triangles = 0;
};

/// The closed form for a point on a floor at distance `d` from a wall that stands at right angles
/// to it (both larger than R): the wall hides the directions whose disk projection lies beyond
/// d / R, a circular segment, so AO = 1 - (acos(s) - s sqrt(1 - s^2)) / pi with s = d / R (< 1).
double isrCreaseVisibility(double distance, double radius);

/**
 * How well a pass's darkening follows the truth, over the pixels where the truth is known and the
 * plain frame is not black: darkening = the pass's luminance / the plain frame's (both passes
 * multiply the lit colour by their factor). StrengthA and Intercept fit darkening ~ a AO + b (least
 * squares); ResidualAO is the mean absolute residual of that fit divided by a (in AO units; large
 * when a is small); Halo is the mean of 1 - darkening where the truth is above 0.95 (darkening
 * where nothing occludes).
 */
struct isrAOAgreement
{
  double Pearson = 0.0;
  double StrengthA = 0.0;
  double Intercept = 0.0;
  double ResidualAO = 0.0;
  double Halo = 0.0;
  std::size_t Pixels = 0;
};
/// Frames as RGB bytes, rows bottom to top, the size of `truth`.
isrAOAgreement isrCompareWithTruth(const std::vector<float>& truth,
  const std::vector<unsigned char>& plainRGB, const std::vector<unsigned char>& passRGB);
/// The darkening per pixel (NaN where it is not compared), for pictures.
std::vector<float> isrDarkening(const std::vector<float>& truth, const std::vector<unsigned char>& plainRGB,
  const std::vector<unsigned char>& passRGB);

#endif
