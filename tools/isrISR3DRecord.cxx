#include "isrISR3DRecord.h"

#include "vtkISRJson.h"
#include "vtkISRReplaceFile.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace
{
const vtkISRJson& Member(
  const vtkISRJson& document, const std::string& key, vtkISRJson::Type type, const std::string& path)
{
  const vtkISRJson* value = document.Find(key);
  if (!value || value->GetType() != type)
    throw std::runtime_error(path + ": \"" + key + "\" is missing or of the wrong type");
  return *value;
}

double Number(const vtkISRJson& document, const std::string& key, const std::string& path)
{
  const double value = Member(document, key, vtkISRJson::Type::Number, path).AsNumber();
  if (!std::isfinite(value))
    throw std::runtime_error(path + ": \"" + key + "\" is not a finite number");
  return value;
}
}

void isrISR3D::ConversionRecord::Save(const std::string& path) const
{
  vtkISRJson document = vtkISRJson::MakeObject();
  document.Set("format", "isr3d-run");
  document.Set("version", FormatVersion);
  document.Set("base_name", this->BaseName);
  document.Set("files", this->Checkpoints ? "checkpoints" : "outputs");
  document.Set("time_step_hours", this->TimeStepHours);
  document.Set("cut_y", this->CutY);
  document.Set("agent_scale", this->RadiusScale);
  document.Set("agent_spacing", this->SpacingOfRadius);
  document.Set("proxy_fraction", this->ProxyFraction);
  document.Set("cell_data", this->CellData);
  document.Set("nan", this->Nan);
  document.Set("lumen", this->Lumen);
  const std::string text = document.Dump() + "\n";
  vtkISRReplaceFile::Write(
    path, [&text](std::FILE* file) { return std::fwrite(text.data(), 1, text.size(), file) == text.size(); });
}

isrISR3D::ConversionRecord isrISR3D::ConversionRecord::Load(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error(path + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  vtkISRJson document;
  std::string error;
  if (!vtkISRJson::Parse(text.str(), document, error))
    throw std::runtime_error(path + ": " + error);
  if (!document.IsObject() || !document.Find("format") || !document.Find("format")->IsString() ||
      document.Find("format")->AsString() != "isr3d-run")
    throw std::runtime_error(path + ": not a record of a converted ISR3D run");
  if (Number(document, "version", path) > FormatVersion)
    throw std::runtime_error(path + ": version " +
                             std::to_string(static_cast<long long>(Number(document, "version", path))) +
                             " is newer than this isr reads (" + std::to_string(FormatVersion) + ")");
  ConversionRecord record;
  record.BaseName = Member(document, "base_name", vtkISRJson::Type::String, path).AsString();
  const std::string files = Member(document, "files", vtkISRJson::Type::String, path).AsString();
  if (files != "checkpoints" && files != "outputs")
    throw std::runtime_error(path + ": \"files\" is \"" + files + "\", not \"outputs\" or \"checkpoints\"");
  record.Checkpoints = files == "checkpoints";
  record.TimeStepHours = Number(document, "time_step_hours", path);
  record.CutY = Number(document, "cut_y", path);
  record.RadiusScale = Number(document, "agent_scale", path);
  record.SpacingOfRadius = Number(document, "agent_spacing", path);
  record.ProxyFraction = Number(document, "proxy_fraction", path);
  record.CellData = Member(document, "cell_data", vtkISRJson::Type::String, path).AsString();
  record.Nan = Member(document, "nan", vtkISRJson::Type::String, path).AsString();
  record.Lumen = Member(document, "lumen", vtkISRJson::Type::Bool, path).AsBool();
  return record;
}
