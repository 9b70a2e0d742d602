#include "vtkISRSceneRequests.h"

#include "vtkISRScene.h"

vtkISRCache::Request vtkISRSceneRequests::Make(
  const vtkISRScene& scene, int variant, int element, int step, bool proxy, int attribute)
{
  vtkISRCache::Request request;
  const std::string mesh =
    proxy ? scene.ProxyPath(variant, element, step) : scene.MeshPath(variant, element, step);
  if (attribute < 0)
  {
    request.Id = { variant, element, step, proxy ? vtkISRCache::Kind::Proxy : vtkISRCache::Kind::Mesh, -1 };
    request.Path = mesh;
  }
  else
  {
    request.Id = { variant, element, step,
      proxy ? vtkISRCache::Kind::ProxyAttribute : vtkISRCache::Kind::Attribute, attribute };
    request.Path = vtkISRScene::AttributePath(mesh, scene.Attributes[attribute].Name);
  }
  return request;
}

std::vector<vtkISRCache::Request> vtkISRSceneRequests::ForElement(const vtkISRScene& scene, int variant,
  int element, int step, bool proxy, const std::vector<int>& attributes)
{
  std::vector<vtkISRCache::Request> requests{ Make(scene, variant, element, step, proxy) };
  for (const int a : attributes)
    if (scene.ElementHasAttribute(element, a))
      requests.push_back(Make(scene, variant, element, step, proxy, a));
  return requests;
}
