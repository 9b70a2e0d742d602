#include "isrAOCases.h"

#include "vtkActor.h"
#include "vtkAppendPolyData.h"
#include "vtkBoundingBox.h"
#include "vtkCamera.h"
#include "vtkClipPolyData.h"
#include "vtkCylinderSource.h"
#include "vtkLineSource.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPlaneSource.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegularPolygonSource.h"
#include "vtkRenderer.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTubeFilter.h"

#include <cmath>

namespace
{
constexpr double Pi = 3.14159265358979323846;

vtkSmartPointer<vtkPolyData> Plane(const std::array<double, 3>& origin, const std::array<double, 3>& first,
  const std::array<double, 3>& second)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(origin.data());
  plane->SetPoint1(first[0], first[1], first[2]);
  plane->SetPoint2(second[0], second[1], second[2]);
  plane->SetResolution(32, 32);
  plane->Update();
  return plane->GetOutput();
}

vtkSmartPointer<vtkPolyData> Transformed(vtkPolyData* mesh, vtkTransform* transform)
{
  vtkNew<vtkTransformPolyDataFilter> filter;
  filter->SetInputData(mesh);
  filter->SetTransform(transform);
  filter->Update();
  return filter->GetOutput();
}

/// A tube of radius `radius` about a polyline.
vtkSmartPointer<vtkPolyData> Strut(vtkPolyData* centreLine, double radius)
{
  vtkNew<vtkTubeFilter> tube;
  tube->SetInputData(centreLine);
  tube->SetRadius(radius);
  tube->SetNumberOfSides(12);
  tube->CappingOn();
  tube->Update();
  return tube->GetOutput();
}

/// The half of a mesh with y >= 0.
vtkSmartPointer<vtkPolyData> UpperHalf(vtkPolyData* mesh)
{
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0, 0, 0);
  plane->SetNormal(0, 1, 0);
  vtkNew<vtkClipPolyData> clip;
  clip->SetInputData(mesh);
  clip->SetClipFunction(plane);
  clip->Update();
  return clip->GetOutput();
}
}

void isrAOCase::View(vtkCamera* camera) const
{
  camera->SetFocalPoint(this->FocalPoint.data());
  camera->SetPosition(this->Position.data());
  camera->SetViewUp(this->ViewUp.data());
  camera->SetViewAngle(this->ViewAngle);
}

void isrAOCase::Show(vtkRenderer* renderer) const
{
  for (std::size_t i = 0; i < this->Meshes.size(); ++i)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(this->Meshes[i]);
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(this->Colors[i][0], this->Colors[i][1], this->Colors[i][2]);
    renderer->AddActor(actor);
  }
  this->View(renderer->GetActiveCamera());
  renderer->ResetCameraClippingRange();
}

std::vector<vtkPolyData*> isrAOCase::Surfaces() const
{
  std::vector<vtkPolyData*> surfaces;
  for (const auto& mesh : this->Meshes)
    surfaces.push_back(mesh);
  return surfaces;
}

double isrAOCase::Diagonal() const
{
  vtkBoundingBox box;
  for (const auto& mesh : this->Meshes)
    box.AddBounds(mesh->GetBounds());
  return box.GetDiagonalLength();
}

void isrAOCase::Transform(double scale, const std::array<double, 3>& offset)
{
  vtkNew<vtkTransform> transform;
  transform->Translate(offset.data());
  transform->Scale(scale, scale, scale);
  for (auto& mesh : this->Meshes)
    mesh = Transformed(mesh, transform);
  for (int k = 0; k < 3; ++k)
  {
    this->Position[k] = this->Position[k] * scale + offset[k];
    this->FocalPoint[k] = this->FocalPoint[k] * scale + offset[k];
  }
}

isrAOCase isrAOCrease()
{
  isrAOCase crease;
  crease.Name = "crease";
  crease.Meshes.push_back(Plane({ 0, -1, 0 }, { 2, -1, 0 }, { 0, 1, 0 })); // floor z = 0, x in [0, 2]
  crease.Meshes.push_back(Plane({ 0, -1, 0 }, { 0, 1, 0 }, { 0, -1, 2 })); // wall x = 0, z in [0, 2]
  crease.Colors = { { 0.85, 0.85, 0.85 }, { 0.85, 0.85, 0.85 } };
  crease.FocalPoint = { 0.5, 0, 0.5 };
  crease.Position = { 4.5, -2.5, 3.5 };
  return crease;
}

isrAOCase isrAOStentedTube()
{
  isrAOCase tube;
  tube.Name = "stented_tube";
  vtkNew<vtkCylinderSource> wall; // along y
  wall->SetRadius(1.0);
  wall->SetHeight(8.0);
  wall->SetResolution(160);
  wall->CappingOff();
  wall->Update();
  vtkNew<vtkTransform> alongX;
  alongX->RotateZ(90);
  tube.Meshes.push_back(UpperHalf(Transformed(wall->GetOutput(), alongX)));
  vtkNew<vtkAppendPolyData> struts;
  const double strutRadius = 0.04, onWall = 1.0 - strutRadius;
  for (int ring = 0; ring < 5; ++ring)
  {
    vtkNew<vtkRegularPolygonSource> circle; // about x, at x = -3 .. 3
    circle->SetNumberOfSides(96);
    circle->SetRadius(onWall);
    circle->SetCenter(-3.0 + 1.5 * ring, 0, 0);
    circle->SetNormal(1, 0, 0);
    circle->GeneratePolygonOff();
    circle->Update();
    struts->AddInputData(Strut(circle->GetOutput(), strutRadius));
  }
  for (int line = 1; line <= 3; ++line)
  {
    const double angle = line * Pi / 4.0; // 45, 90 and 135 degrees from +z towards +y
    vtkNew<vtkLineSource> centre;
    centre->SetPoint1(-3.0, onWall * std::sin(angle), onWall * std::cos(angle));
    centre->SetPoint2(3.0, onWall * std::sin(angle), onWall * std::cos(angle));
    centre->SetResolution(32);
    centre->Update();
    struts->AddInputData(Strut(centre->GetOutput(), strutRadius));
  }
  struts->Update();
  tube.Meshes.push_back(UpperHalf(struts->GetOutput()));
  tube.Colors = { { 0.93, 0.80, 0.68 }, { 0.72, 0.73, 0.78 } };
  tube.FocalPoint = { 0, 0.5, 0 };
  tube.Position = { 2.0, -7.0, 1.5 };
  return tube;
}
