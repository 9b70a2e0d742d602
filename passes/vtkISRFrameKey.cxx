#include "vtkISRFrameKey.h"

#include "vtkISRCutoffMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCollectionIterator.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMapper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkScalarsToColors.h"
#include "vtkShaderProperty.h"
#include "vtkTexture.h"
#include "vtkTransform.h"
#include "vtkUniforms.h"

#include <algorithm>
#include <cstring>
#include <functional>

namespace
{
std::uint64_t Identity(const void* object)
{
  return reinterpret_cast<std::uintptr_t>(object);
}

std::uint64_t Bits(double value)
{
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

// A texture fed by a pipeline is brought up to date by its own render, which a composited frame
// does not run: it is updated here.
void AppendTexture(vtkISRFrameKey::Key& key, std::size_t name, vtkTexture* texture)
{
  if (texture->GetNumberOfInputConnections(0) > 0)
    texture->Update();
  vtkDataObject* image = texture->GetInputDataObject(0, 0);
  key.insert(key.end(), { name, Identity(texture), texture->GetMTime(), image ? image->GetMTime() : 0 });
}

void AppendUniforms(vtkISRFrameKey::Key& key, vtkUniforms* uniforms, const std::vector<std::string>& ignored)
{
  const int count = uniforms->GetNumberOfUniforms();
  for (int i = 0; i < count; ++i)
  {
    const std::string name = uniforms->GetNthUniformName(i);
    if (std::find(ignored.begin(), ignored.end(), name) != ignored.end())
      continue;
    key.push_back(std::hash<std::string>()(name));
    std::vector<float> floats;
    std::vector<int> ints;
    if (uniforms->GetUniform(name.c_str(), floats))
      for (float f : floats)
      {
        std::uint32_t bits;
        std::memcpy(&bits, &f, sizeof bits);
        key.push_back(bits);
      }
    else if (uniforms->GetUniform(name.c_str(), ints))
      key.insert(key.end(), ints.begin(), ints.end());
  }
}
}

void vtkISRFrameKey::AppendView(Key& key, vtkRenderer* renderer, const int viewport[4])
{
  vtkCamera* camera = renderer->GetActiveCamera();
  // Not the renderer's MTime: a new pass or background changes it too, and neither is drawn by
  // the props.
  key.insert(key.end(), { static_cast<std::uint64_t>(viewport[0]), static_cast<std::uint64_t>(viewport[1]),
                          static_cast<std::uint64_t>(viewport[2]), static_cast<std::uint64_t>(viewport[3]),
                          static_cast<std::uint64_t>(renderer->GetTwoSidedLighting()),
                          static_cast<std::uint64_t>(renderer->GetLightFollowCamera()),
                          static_cast<std::uint64_t>(renderer->GetUseImageBasedLighting()),
                          Identity(renderer->GetEnvironmentTexture()), Identity(camera), camera->GetMTime(),
                          renderer->GetLights()->GetMTime() });
  // The window's context (layers of a context that was replaced are gone) and VTK's global
  // coincident-topology settings (static: they modify no object).
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  double polygon[2], line[2], point;
  vtkMapper::GetResolveCoincidentTopologyPolygonOffsetParameters(polygon[0], polygon[1]);
  vtkMapper::GetResolveCoincidentTopologyLineOffsetParameters(line[0], line[1]);
  vtkMapper::GetResolveCoincidentTopologyPointOffsetParameter(point);
  key.insert(
    key.end(), { Identity(window), window ? window->GetContextCreationTime() : 0,
                 static_cast<std::uint64_t>(vtkMapper::GetResolveCoincidentTopology()), Bits(polygon[0]),
                 Bits(polygon[1]), Bits(line[0]), Bits(line[1]), Bits(point),
                 Bits(vtkMapper::GetResolveCoincidentTopologyZShift()),
                 static_cast<std::uint64_t>(vtkMapper::GetResolveCoincidentTopologyPolygonOffsetFaces()) });
  if (auto* opengl = vtkOpenGLRenderer::SafeDownCast(renderer))
  {
    vtkTransform* transform = opengl->GetUserLightTransform();
    key.insert(key.end(), { Identity(transform), transform ? transform->GetMTime() : 0 });
  }
  vtkCollectionSimpleIterator it;
  vtkLightCollection* lights = renderer->GetLights();
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
    key.insert(key.end(), { Identity(light), light->GetMTime() });
}

void vtkISRFrameKey::AppendActor(
  Key& key, vtkActor* actor, const std::vector<std::string>& ignoredFragmentUniforms)
{
  vtkMapper* mapper = actor->GetMapper();
  // A pipeline upstream may have changed: the actor's render would update it now.
  if (mapper->GetNumberOfInputConnections(0) > 0)
    mapper->Update();
  vtkDataObject* input = mapper->GetInputDataObject(0, 0);
  vtkShaderProperty* shaders = actor->GetShaderProperty();
  key.insert(key.end(), { Identity(actor), actor->GetMTime(), Identity(mapper), mapper->GetMTime(),
                          Identity(input), input ? input->GetMTime() : 0, shaders->GetMTime(),
                          mapper->GetScalarVisibility() ? mapper->GetLookupTable()->GetMTime() : 0 });
  if (auto* ours = vtkISRCutoffMapper::SafeDownCast(mapper))
    key.push_back(ours->GetClipTime()); // its clip planes are its own, outside VTK's collection
  if (vtkPlaneCollection* planes = mapper->GetClippingPlanes())
  {
    vtkCollectionSimpleIterator it;
    planes->InitTraversal(it);
    while (vtkPlane* plane = planes->GetNextPlane(it))
      key.insert(key.end(), { Identity(plane), plane->GetMTime() });
  }
  AppendUniforms(key, shaders->GetVertexCustomUniforms(), {});
  AppendUniforms(key, shaders->GetGeometryCustomUniforms(), {});
  AppendUniforms(key, shaders->GetFragmentCustomUniforms(), ignoredFragmentUniforms);
  if (vtkTexture* texture = actor->GetTexture())
    AppendTexture(key, 0, texture);
  for (const auto& named : actor->GetProperty()->GetAllTextures())
    AppendTexture(key, std::hash<std::string>()(named.first), named.second);
}
