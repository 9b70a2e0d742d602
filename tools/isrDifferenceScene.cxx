#include "isrDifferenceScene.h"

#include "vtkISRBinWriter.h"
#include "vtkISRRunDifference.h"
#include "vtkISRStagingFolder.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace fs = std::filesystem;

isrDifferenceScene::isrDifferenceScene(const vtkISRScene& a, int variant, int element, int attribute)
  : A(a)
  , Variant(variant)
  , Element(element)
  , Attribute(attribute)
{
}

isrDifferenceScene::~isrDifferenceScene() = default;

std::string isrDifferenceScene::AttributeName(const vtkISRScene& a, int attribute)
{
  return attribute < 0 ? "distance_from_b" : a.Attributes[attribute].Name + "_difference";
}

void isrDifferenceScene::Begin(
  const std::string& folder, const std::vector<vtkISRStepPairing::StepPair>& pairs)
{
  if (fs::exists(folder) && !fs::is_empty(folder))
    throw std::runtime_error(folder + ": not empty (--scene writes a new scene into a new or empty folder)");
  this->Out = vtkISRScene();
  this->Out.Name = "difference from B: " + this->A.Name;
  this->Out.LengthUnit = this->A.LengthUnit;
  this->Out.TimeUnit = this->A.TimeUnit;
  this->Out.Axis = this->A.Axis;
  this->Out.Variants = { this->A.Variants[this->Variant] };
  this->Out.Elements = this->A.Elements;
  this->Out.Attributes = this->A.Attributes;
  vtkISRScene::Attribute difference;
  difference.Name = AttributeName(this->A, this->Attribute);
  difference.Unit = this->Attribute < 0 ? this->A.LengthUnit : this->A.Attributes[this->Attribute].Unit;
  difference.Elements = { this->A.Elements[this->Element].Name };
  this->Out.Attributes.push_back(difference);
  for (std::size_t k = 0; k < pairs.size(); ++k)
    this->Out.TimeSteps.push_back({ static_cast<std::int64_t>(k), pairs[k].Time });
  this->Out.MeshPattern = "{element}_{timestep:04}.bin";
  if (this->A.FindAttribute(difference.Name) >= 0)
    throw std::runtime_error(this->A.Directory + ": the scene has an attribute named \"" + difference.Name +
                             "\" already: the difference scene cannot add it");
  this->Staging = std::make_unique<vtkISRStagingFolder>(folder);
  this->Out.Directory = this->Staging->GetPath();
}

void isrDifferenceScene::Link(const std::string& from, const std::string& to)
{
  std::error_code error;
  fs::create_hard_link(from, to, error);
  if (error)
    fs::copy_file(from, to, fs::copy_options::overwrite_existing); // throws naming the files
}

void isrDifferenceScene::AddStep(int k, int stepA, const std::vector<float>& differences)
{
  try
  {
    this->WriteStep(k, stepA, differences);
  }
  catch (const std::exception& e)
  {
    // The files are written in the staging folder: the message names where they were going.
    throw std::runtime_error(this->Staging->Translate(e.what()));
  }
}

void isrDifferenceScene::WriteStep(int k, int stepA, const std::vector<float>& differences)
{
  for (int e = 0; e < static_cast<int>(this->A.Elements.size()); ++e)
  {
    const std::string from = this->A.MeshPath(this->Variant, e, stepA);
    const std::string to = this->Out.MeshPath(0, e, k);
    this->Link(from, to);
    for (int a = 0; a < static_cast<int>(this->A.Attributes.size()); ++a)
      if (this->A.ElementHasAttribute(e, a) &&
          fs::exists(vtkISRScene::AttributePath(from, this->A.Attributes[a].Name)))
        this->Link(vtkISRScene::AttributePath(from, this->A.Attributes[a].Name),
          vtkISRScene::AttributePath(to, this->A.Attributes[a].Name));
  }
  const std::string mesh = this->Out.MeshPath(0, this->Element, k);
  this->Largest = std::max(this->Largest, vtkISRRunDifference::LargestMagnitude(differences));
  const std::string& name = this->Out.Attributes.back().Name;
  vtkISRBinWriter::WriteAttribute(
    vtkISRScene::AttributePath(mesh, name), name, differences.data(), differences.size());
}

void isrDifferenceScene::Commit()
{
  auto& difference = this->Out.Attributes.back();
  difference.HasRange = true;
  const double m = this->Largest > 0 ? this->Largest : 1.0;
  difference.Range = { { -m, m } };
  try
  {
    this->Out.Save(this->Staging->GetPath() + "/scene.isr");
    this->Staging->Commit("scene.isr");
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error(this->Staging->Translate(e.what()));
  }
}
