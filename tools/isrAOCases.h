/**
 * @brief   The shapes `isr bench ao` and TestAOGroundTruth measure ambient occlusion on, each with
 *          the camera it is seen from.
 *
 * Crease: a floor and a wall at right angles (2 x 2 each), whose ray-traced AO has a closed form
 * (isrCreaseVisibility), seen obliquely so both faces and the crease fill the frame. Stented
 * tube: a tube of radius 1 and length 8 along x with ring and longitudinal struts (radius 0.04)
 * on its inner wall, the half with y > 0, seen through the cut. Both can be scaled and moved
 * (invariance: the same shape in millimetres far from the origin gives the same picture).
 */
#ifndef isrAOCases_h
#define isrAOCases_h

#include "vtkSmartPointer.h"

#include <array>
#include <string>
#include <vector>

class vtkCamera;
class vtkPolyData;
class vtkRenderer;

struct isrAOCase
{
  std::string Name;
  std::vector<vtkSmartPointer<vtkPolyData>> Meshes;
  std::vector<std::array<double, 3>> Colors; ///< one per mesh
  std::array<double, 3> Position{}, FocalPoint{}, ViewUp{ 0, 0, 1 };
  double ViewAngle = 30.0;

  /// Puts the camera where the case is seen from.
  void View(vtkCamera* camera) const;
  /// Adds an actor per mesh in its colour (no scalar colouring) and puts the renderer's camera
  /// where the case is seen from.
  void Show(vtkRenderer* renderer) const;
  /// The meshes, as isrAOGroundTruth takes them.
  std::vector<vtkPolyData*> Surfaces() const;
  /// The diagonal of the meshes' bounds (the radii are fractions of it).
  double Diagonal() const;
  /// Scales the case about the origin by `scale`, then moves it by `offset` (meshes and camera).
  void Transform(double scale, const std::array<double, 3>& offset);
};

isrAOCase isrAOCrease();
isrAOCase isrAOStentedTube();

#endif
