#include "vtkISRColorMapping.h"

#include "vtkActor.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkScalarBarActor.h"
#include "vtkShaderProperty.h"
#include "vtkTextProperty.h"
#include "vtkTexture.h"
#include "vtkUniforms.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>

namespace
{
constexpr int TextureSize = 256;
const char* TextureName = "isrColormap";
const char* VertexAttribute = "isrValue";

const char* VertexDeclaration = "//VTK::PositionVC::Dec\nin float isrValue;\nout float isrValueVSOutput;\n";
const char* VertexImplementation = "//VTK::PositionVC::Impl\n  isrValueVSOutput = isrValue;\n";

// Before lighting, where VTK sets the material colour: lighting, SSAO and shadows then apply to
// the mapped colour as to any other.
const char* FragmentImplementation = R"(//VTK::Color::Impl
  if (isrValueVSOutput < isrCutoffLow || isrValueVSOutput > isrCutoffHigh)
  {
    discard;
  }
  {
    float isrPosition = isrScalePosition(isrValueVSOutput, isrRangeLow, isrRangeHigh);
    vec3 isrColor = texture(isrColormap, vec2((isrPosition * 255.0 + 0.5) / 256.0, 0.5)).rgb;
    ambientColor = ambientIntensity * isrColor;
    diffuseColor = diffuseIntensity * isrColor;
  }
)";

vtkSmartPointer<vtkTexture> MakeTexture(const vtkISRColorMaps::ColorMap& map)
{
  const std::vector<unsigned char> texels = vtkISRColorMaps::Texels(map, TextureSize);
  vtkNew<vtkImageData> image;
  image->SetDimensions(TextureSize, 1, 1);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(TextureSize);
  std::copy(texels.begin(), texels.end(), colors->GetPointer(0));
  image->GetPointData()->SetScalars(colors);
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(image);
  texture->InterpolateOn();
  texture->RepeatOff();
  texture->EdgeClampOn();
  return texture;
}

void SetCutoffUniforms(vtkActor* actor, double low, double high)
{
  vtkUniforms* uniforms = actor->GetShaderProperty()->GetFragmentCustomUniforms();
  // float uniforms: clamp so that "no cutoff" (+-1e300) stays representable.
  uniforms->SetUniformf("isrCutoffLow", static_cast<float>(std::max(low, -3e38)));
  uniforms->SetUniformf("isrCutoffHigh", static_cast<float>(std::min(high, 3e38)));
}
}

void vtkISRColorMapping::Apply(vtkActor* actor, const Settings& settings)
{
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  vtkShaderProperty* shaders = actor->GetShaderProperty();
  if (!settings.Enabled || !mapper)
  {
    shaders->ClearVertexShaderReplacement("//VTK::PositionVC::Dec", true);
    shaders->ClearVertexShaderReplacement("//VTK::PositionVC::Impl", true);
    shaders->ClearFragmentShaderReplacement("//VTK::PositionVC::Dec", true);
    shaders->ClearFragmentShaderReplacement("//VTK::Color::Impl", true);
    shaders->ClearFragmentShaderReplacement("//VTK::TCoord::Impl", true);
    actor->GetProperty()->RemoveTexture(TextureName);
    // No cutoff uniforms without the shader that applies them (GetCutoff() reports none).
    vtkUniforms* uniforms = shaders->GetFragmentCustomUniforms();
    uniforms->RemoveUniform("isrCutoffLow");
    uniforms->RemoveUniform("isrCutoffHigh");
    if (mapper)
      mapper->RemoveVertexAttributeMapping(VertexAttribute);
    return;
  }
  mapper->ScalarVisibilityOff(); // the colour comes from the shader, not from CPU-mapped scalars
  mapper->MapDataArrayToVertexAttribute(
    VertexAttribute, settings.Attribute.c_str(), vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  // vtkProperty warns when a named texture is replaced: a re-applied mapping removes it first.
  actor->GetProperty()->RemoveTexture(TextureName);
  actor->GetProperty()->SetTexture(TextureName, MakeTexture(settings.ColorMap));
  shaders->AddVertexShaderReplacement("//VTK::PositionVC::Dec", true, VertexDeclaration, false);
  shaders->AddVertexShaderReplacement("//VTK::PositionVC::Impl", true, VertexImplementation, false);
  shaders->AddFragmentShaderReplacement("//VTK::PositionVC::Dec", true,
    "//VTK::PositionVC::Dec\nin float isrValueVSOutput;\n" + vtkISRColorMaps::GLSLPosition(settings.Scale),
    false);
  shaders->AddFragmentShaderReplacement("//VTK::Color::Impl", true, FragmentImplementation, false);
  // VTK treats a property texture as a colour texture and, where the data has texture
  // coordinates, multiplies the fragment by it: the colormap must not be applied twice.
  shaders->AddFragmentShaderReplacement("//VTK::TCoord::Impl", true, "", false);
  SetRange(actor, settings.Range[0], settings.Range[1]);
  SetCutoffUniforms(actor, settings.Cutoff[0], settings.Cutoff[1]);
}

void vtkISRColorMapping::SetCutoff(vtkActor* actor, double low, double high)
{
  SetCutoffUniforms(actor, low, high);
}

bool vtkISRColorMapping::GetCutoff(vtkActor* actor, float& low, float& high)
{
  vtkUniforms* uniforms = actor->GetShaderProperty()->GetFragmentCustomUniforms();
  return uniforms->GetUniformf("isrCutoffLow", low) && uniforms->GetUniformf("isrCutoffHigh", high);
}

const char* vtkISRColorMapping::GetValueAttributeName()
{
  return VertexAttribute;
}

void vtkISRColorMapping::SetRange(vtkActor* actor, double low, double high)
{
  vtkUniforms* uniforms = actor->GetShaderProperty()->GetFragmentCustomUniforms();
  uniforms->SetUniformf("isrRangeLow", static_cast<float>(low));
  uniforms->SetUniformf("isrRangeHigh", static_cast<float>(high));
}

vtkSmartPointer<vtkLookupTable> vtkISRColorMapping::MakeLookupTable(const Settings& settings)
{
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(TextureSize);
  const double low = settings.Range[0], high = settings.Range[1];
  const bool log = settings.Scale.Type == vtkISRColorMaps::ScaleType::Log && high > 0;
  if (log)
  {
    // VTK's log table spaces entries in log10 exactly as the log scale does.
    table->SetScaleToLog10();
    table->SetRange(std::max(low, high * 1e-6), high);
  }
  else
  {
    table->SetRange(low, high > low ? high : low + 1);
  }
  for (int i = 0; i < TextureSize; ++i)
  {
    const double fraction = static_cast<double>(i) / (TextureSize - 1);
    const double position =
      log ? fraction : vtkISRColorMaps::ToPosition(settings.Scale, low + fraction * (high - low), low, high);
    const auto c = vtkISRColorMaps::Evaluate(settings.ColorMap, position);
    table->SetTableValue(i, c[0], c[1], c[2], 1.0);
  }
  table->Build();
  return table;
}

void vtkISRColorMapping::ConfigureScalarBar(
  vtkScalarBarActor* bar, const Settings& settings, const std::string& title, bool constant)
{
  vtkSmartPointer<vtkLookupTable> table = MakeLookupTable(settings);
  std::vector<double> ticks =
    constant ? std::vector<double>{ settings.Range[0] }
             : vtkISRColorMaps::Ticks(settings.Scale, settings.Range[0], settings.Range[1], 5);
  if (constant)
  {
    // One colour, the one the value is drawn with, and the value in the middle of the bar.
    const auto c = vtkISRColorMaps::Evaluate(settings.ColorMap, 0.0);
    for (vtkIdType i = 0; i < table->GetNumberOfTableValues(); ++i)
      table->SetTableValue(i, c[0], c[1], c[2], 1.0);
    table->SetScaleToLinear();
    table->SetRange(settings.Range[0] - 0.5, settings.Range[0] + 0.5);
  }
  vtkNew<vtkDoubleArray> labels;
  for (const double tick : ticks)
    labels->InsertNextValue(tick);
  bar->SetLookupTable(table);
  bar->SetCustomLabels(labels);
  bar->SetUseCustomLabels(true);
  bar->SetLabelFormat(vtkISRColorMaps::TickFormat(ticks).c_str());
  bar->SetTitle(title.c_str());
}

vtkSmartPointer<vtkScalarBarActor> vtkISRColorMapping::MakeScalarBar(const Settings& settings)
{
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  ConfigureScalarBar(bar, settings, settings.Attribute);
  bar->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
  bar->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);
  return bar;
}
