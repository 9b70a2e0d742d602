// The scene panel of isrMainWindow: variant, elements, colour mapping, passes.
#include "isrMainWindow.h"

#include "isrRangeSlider.h"

#include "vtkISRSSAOPass.h"
#include "vtkISRScene.h"
#include "vtkISRSceneView.h"
#include "vtkISRShadowCubePass.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <cmath>
#include <vector>

namespace
{
enum Column
{
  NameColumn = 0,
  VisibleColumn = 1,
  MappedColumn = 2,
  OpacityColumn = 3
};
}

QWidget* isrMainWindow::BuildScenePanel()
{
  auto* panel = new QWidget(this);
  panel->setFixedWidth(344); // the element list shows names such as "endothelium" whole
  auto* layout = new QVBoxLayout(panel);
  layout->addWidget(this->BuildSceneGroup(panel));
  layout->addWidget(this->BuildColourGroup(panel));
  layout->addWidget(this->BuildDepthCueGroup(panel));
  layout->addStretch(1);
  return panel;
}

/// The variant and the element list (shown, coloured, opacity).
QGroupBox* isrMainWindow::BuildSceneGroup(QWidget* parent)
{
  auto* scene = new QGroupBox(tr("Scene"), parent);
  auto* sceneForm = new QFormLayout(scene);
  this->VariantBox = new QComboBox(scene);
  sceneForm->addRow(tr("Variant"), this->VariantBox);
  connect(this->VariantBox, &QComboBox::currentTextChanged, this,
    [this](const QString& name)
    {
      if (this->Populating || name.isEmpty())
        return;
      this->SceneView->SetVariant(name.toStdString());
      this->Render();
    });
  this->ElementList = new QTreeWidget(scene);
  this->ElementList->setColumnCount(4);
  this->ElementList->setHeaderLabels({ tr("Element"), tr("Shown"), tr("Coloured"), tr("Opacity") });
  this->ElementList->setRootIsDecorated(false);
  this->ElementList->header()->setStretchLastSection(false);
  this->ElementList->header()->setSectionResizeMode(NameColumn, QHeaderView::Stretch);
  this->ElementList->header()->setSectionResizeMode(VisibleColumn, QHeaderView::ResizeToContents);
  this->ElementList->header()->setSectionResizeMode(MappedColumn, QHeaderView::ResizeToContents);
  this->ElementList->header()->setSectionResizeMode(OpacityColumn, QHeaderView::ResizeToContents);
  connect(this->ElementList, &QTreeWidget::itemChanged, this, &isrMainWindow::OnElementChanged);
  this->ElementList->setMinimumHeight(110);
  this->ElementList->setMaximumHeight(160);
  sceneForm->addRow(this->ElementList);
  return scene;
}

/// Attribute, colormap, scale, range and the cutoff (slider and typed fields).
QGroupBox* isrMainWindow::BuildColourGroup(QWidget* parent)
{
  auto* colour = new QGroupBox(tr("Colour mapping"), parent);
  auto* colourForm = new QFormLayout(colour);
  this->AttributeBox = new QComboBox(colour);
  this->ColorMapBox = new QComboBox(colour);
  this->ScaleBox = new QComboBox(colour);
  this->RangeModeBox = new QComboBox(colour);
  for (const auto& map : this->SceneView->GetRegistry().GetColorMaps())
    this->ColorMapBox->addItem(QString::fromStdString(map.Name));
  for (const auto& scale : this->SceneView->GetRegistry().GetScales())
    this->ScaleBox->addItem(QString::fromStdString(scale.Name));
  this->RangeModeBox->addItems({ tr("series"), tr("current"), tr("manual") });
  this->RangeModeBox->setToolTip(tr("Colour range: the whole series, the current time step, or your own"));
  colourForm->addRow(tr("Attribute"), this->AttributeBox);
  colourForm->addRow(tr("Colormap"), this->ColorMapBox);
  colourForm->addRow(tr("Scale"), this->ScaleBox);
  colourForm->addRow(tr("Range"), this->RangeModeBox);
  auto* manual = new QWidget(colour);
  auto* manualRow = new QHBoxLayout(manual);
  manualRow->setContentsMargins(0, 0, 0, 0);
  this->ManualLow = new QDoubleSpinBox(manual);
  this->ManualHigh = new QDoubleSpinBox(manual);
  for (QDoubleSpinBox* box : { this->ManualLow, this->ManualHigh })
  {
    box->setDecimals(4);
    box->setRange(-1e12, 1e12);
    manualRow->addWidget(box);
  }
  colourForm->addRow(tr("Manual"), manual);
  this->CutoffSlider = new isrRangeSlider(colour);
  colourForm->addRow(this->CutoffSlider);
  auto* shown = new QWidget(colour);
  auto* shownRow = new QHBoxLayout(shown);
  shownRow->setContentsMargins(0, 0, 0, 0);
  this->CutoffLowEdit = new QLineEdit(shown);
  this->CutoffHighEdit = new QLineEdit(shown);
  this->CutoffUnit = new QLabel(shown);
  for (QLineEdit* edit : { this->CutoffLowEdit, this->CutoffHighEdit })
  {
    edit->setToolTip(tr("The lowest and highest value shown, in the attribute's unit (Enter applies)"));
    connect(edit, &QLineEdit::editingFinished, this, &isrMainWindow::ApplyCutoffFields);
  }
  shownRow->addWidget(this->CutoffLowEdit, 1);
  shownRow->addWidget(new QLabel(tr("to"), shown));
  shownRow->addWidget(this->CutoffHighEdit, 1);
  shownRow->addWidget(this->CutoffUnit);
  colourForm->addRow(tr("Shown"), shown);

  auto coloring = [this](auto&&...)
  {
    if (!this->Populating)
      this->ApplyColoring();
  };
  connect(this->AttributeBox, &QComboBox::currentTextChanged, this, coloring);
  connect(this->ColorMapBox, &QComboBox::currentTextChanged, this, coloring);
  connect(this->ScaleBox, &QComboBox::currentTextChanged, this, coloring);
  connect(this->RangeModeBox, &QComboBox::currentTextChanged, this, coloring);
  connect(this->ManualLow, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, coloring);
  connect(this->ManualHigh, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, coloring);
  connect(this->CutoffSlider, &isrRangeSlider::CutoffChanged, this, &isrMainWindow::ApplySliderCutoff);
  return colour;
}

/// SSAO and the shadow cube, with their main parameters.
QGroupBox* isrMainWindow::BuildDepthCueGroup(QWidget* parent)
{
  auto* passes = new QGroupBox(tr("Depth cues"), parent);
  auto* passForm = new QFormLayout(passes);
  this->SSAOBox = new QCheckBox(tr("Ambient occlusion (SSAO)"), passes);
  this->SSAOIntensity = new QDoubleSpinBox(passes);
  // Ranges, tooltips and units from the option schema, as the settings dialog's.
  this->SSAOIntensity->setRange(
    vtkISROptionSchema::ssao_intensity::Minimum, vtkISROptionSchema::ssao_intensity::Maximum);
  this->SSAOIntensity->setSingleStep(0.1);
  this->SSAOMode = new QComboBox(passes);
  this->SSAOMode->addItems(QString(vtkISRViewOptions::Find("ssao-mode")->Schema->Choices).split(','));
  this->SSAOKernel = new QSpinBox(passes);
  this->SSAOKernel->setRange(
    vtkISROptionSchema::ssao_kernel_size::Minimum, vtkISROptionSchema::ssao_kernel_size::Maximum);
  this->ShadowCubeBox = new QCheckBox(tr("Shadow cube"), passes);
  this->ShadowStrength = new QDoubleSpinBox(passes);
  this->ShadowStrength->setRange(
    vtkISROptionSchema::shadow_strength::Minimum, vtkISROptionSchema::shadow_strength::Maximum);
  this->ShadowStrength->setSingleStep(0.05);
  this->ShadowColorsBox = new QCheckBox(tr("Shadows in element colours"), passes);
  for (const auto& [widget, name] : std::vector<std::pair<QWidget*, const char*>>{ { this->SSAOBox, "ssao" },
         { this->SSAOIntensity, "ssao-intensity" }, { this->SSAOKernel, "ssao-kernel-size" },
         { this->SSAOMode, "ssao-mode" }, { this->ShadowCubeBox, "shadow-cube" },
         { this->ShadowStrength, "shadow-strength" }, { this->ShadowColorsBox, "shadow-element-colors" } })
    widget->setToolTip(QString::fromStdString(vtkISRViewOptions::Find(name)->Help));
  passForm->addRow(this->SSAOBox);
  passForm->addRow(tr("Intensity"), this->SSAOIntensity);
  passForm->addRow(tr("Mode"), this->SSAOMode);
  passForm->addRow(tr("Samples"), this->SSAOKernel);
  passForm->addRow(this->ShadowCubeBox);
  passForm->addRow(tr("Strength"), this->ShadowStrength);
  passForm->addRow(this->ShadowColorsBox);

  connect(this->SSAOBox, &QCheckBox::toggled, this,
    [this](bool on)
    {
      this->Options.SSAO = on;
      this->SceneView->SetSSAO(on);
      this->Render();
    });
  connect(this->ShadowCubeBox, &QCheckBox::toggled, this,
    [this](bool on)
    {
      this->Options.ShadowCube = on;
      this->SceneView->SetShadowCube(on);
      this->Render();
    });
  connect(this->ShadowColorsBox, &QCheckBox::toggled, this,
    [this](bool on)
    {
      this->Options.ShadowElementColors = on;
      this->SceneView->GetShadowCubePass()->SetElementColors(on);
      this->Render();
    });
  connect(this->SSAOIntensity, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
    [this](double value)
    {
      this->Options.SSAOIntensity = value;
      this->SceneView->GetSSAOPass()->SetIntensity(value);
      this->Render();
    });
  connect(this->SSAOMode, &QComboBox::currentTextChanged, this,
    [this](const QString& mode)
    {
      this->Options.SSAOMode = mode.toStdString();
      this->SceneView->GetSSAOPass()->SetMode(vtkISRSSAOPass::ModeNamed(mode.toStdString()));
      this->Render();
    });
  connect(this->SSAOKernel, QOverload<int>::of(&QSpinBox::valueChanged), this,
    [this](int value)
    {
      this->Options.SSAOKernelSize = value;
      this->SceneView->GetSSAOPass()->SetKernelSize(value);
      this->Render();
    });
  connect(this->ShadowStrength, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
    [this](double value)
    {
      this->Options.ShadowStrength = value;
      this->SceneView->GetShadowCubePass()->SetShadowStrength(value);
      this->Render();
    });
  return passes;
}

void isrMainWindow::PopulateScenePanel()
{
  const QSignalBlocker blockElements(this->ElementList);
  this->Populating = true;
  const vtkISRScene* scene = this->SceneView->GetScene();

  this->VariantBox->clear();
  for (const auto& variant : this->SceneView->GetVariants())
    this->VariantBox->addItem(QString::fromStdString(variant));
  this->VariantBox->setCurrentText(QString::fromStdString(this->SceneView->GetVariant()));

  this->ElementList->clear();
  for (int e = 0; e < this->SceneView->GetNumberOfElements(); ++e)
  {
    auto* item = new QTreeWidgetItem(this->ElementList);
    item->setText(NameColumn, QString::fromStdString(this->SceneView->GetElementName(e)));
    const auto& c = scene->Elements[e].Color;
    item->setIcon(NameColumn,
      [&]
      {
        QPixmap swatch(12, 12);
        swatch.fill(QColor::fromRgbF(c[0], c[1], c[2]));
        return QIcon(swatch);
      }());
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(VisibleColumn, this->SceneView->GetElementVisible(e) ? Qt::Checked : Qt::Unchecked);
    item->setCheckState(
      MappedColumn, this->SceneView->GetElementColorMapped(e) ? Qt::Checked : Qt::Unchecked);
    item->setToolTip(NameColumn, item->text(NameColumn));
    this->ElementList->setItemWidget(item, OpacityColumn, this->MakeOpacitySlider(e));
  }

  this->AttributeBox->clear();
  this->AttributeBox->addItem(tr("(none)"), QString());
  for (const auto& attribute : this->SceneView->GetAttributes())
  {
    const int a = scene->FindAttribute(attribute);
    const std::string unit = a >= 0 ? scene->Attributes[a].Unit : std::string();
    const QString name = QString::fromStdString(attribute);
    this->AttributeBox->addItem(unit.empty() ? name : name + " (" + QString::fromStdString(unit) + ")", name);
  }
  const int attribute = this->AttributeBox->findData(QString::fromStdString(this->SceneView->GetAttribute()));
  this->AttributeBox->setCurrentIndex(std::max(attribute, 0));
  this->ColorMapBox->setCurrentText(QString::fromStdString(this->SceneView->GetColorMap()));
  this->ScaleBox->setCurrentText(QString::fromStdString(this->SceneView->GetScale()));
  this->RangeModeBox->setCurrentIndex(static_cast<int>(this->SceneView->GetRangeMode()));

  this->SSAOBox->setChecked(this->SceneView->GetSSAO());
  this->ShadowCubeBox->setChecked(this->SceneView->GetShadowCube());
  this->SSAOIntensity->setValue(this->SceneView->GetSSAOPass()->GetIntensity());
  this->SSAOKernel->setValue(this->SceneView->GetSSAOPass()->GetKernelSize());
  this->SSAOMode->setCurrentIndex(this->SceneView->GetSSAOPass()->GetMode());
  this->ShadowStrength->setValue(this->SceneView->GetShadowCubePass()->GetShadowStrength());
  this->ShadowColorsBox->setChecked(this->SceneView->GetShadowCubePass()->GetElementColors());

  const int steps = this->SceneView->GetNumberOfTimeSteps();
  {
    const QSignalBlocker blockSlider(this->TimeSlider);
    this->TimeSlider->setRange(0, std::max(steps - 1, 0));
    this->TimeSlider->setValue(this->SceneView->GetTimeStep());
  }
  this->FitTimeLabel();
  this->UpdateTimeLabel();
  this->Populating = false;
  this->UpdateCutoffSlider();
}

void isrMainWindow::ApplyColoring()
{
  try
  {
    this->SceneView->SetAttribute(this->AttributeBox->currentData().toString().toStdString());
    this->SceneView->SetColorMap(this->ColorMapBox->currentText().toStdString());
    this->SceneView->SetScale(this->ScaleBox->currentText().toStdString());
    const int mode = this->RangeModeBox->currentIndex();
    if (mode == 2 && this->ManualLow->value() < this->ManualHigh->value())
      this->SceneView->SetManualRange(this->ManualLow->value(), this->ManualHigh->value());
    else
      this->SceneView->SetRangeMode(
        mode == 1 ? vtkISRSceneView::RangeMode::Current : vtkISRSceneView::RangeMode::Series);
  }
  catch (const std::exception& error)
  {
    this->Error = QString::fromStdString(error.what());
  }
  // The current step's range is known once the step with the attribute has been read.
  this->SceneView->Update();
  this->UpdateCutoffSlider();
  this->Render();
}

void isrMainWindow::UpdateCutoffSlider()
{
  const bool mapped = !this->SceneView->GetAttribute().empty();
  const auto range = this->SceneView->GetColorRange();
  const auto& registry = this->SceneView->GetRegistry();
  this->CutoffSlider->setEnabled(mapped);
  this->CutoffSlider->SetColorMap(*registry.FindColorMap(this->SceneView->GetColorMap()));
  this->CutoffSlider->SetScale(*registry.FindScale(this->SceneView->GetScale()));
  this->CutoffSlider->SetRange(range[0], range[1]);
  if (this->SceneView->HasCutoff())
  {
    const auto cutoff = this->SceneView->GetCutoff();
    this->CutoffSlider->SetCutoff(cutoff[0], cutoff[1]);
  }
  else
    this->CutoffSlider->SetCutoff(range[0], range[1]);
  const bool manual = this->SceneView->GetRangeMode() == vtkISRSceneView::RangeMode::Manual;
  this->ManualLow->setEnabled(manual && mapped);
  this->ManualHigh->setEnabled(manual && mapped);
  if (!manual)
  {
    const QSignalBlocker low(this->ManualLow), high(this->ManualHigh);
    this->ManualLow->setValue(range[0]);
    this->ManualHigh->setValue(range[1]);
  }
  const vtkISRScene* scene = this->SceneView->GetScene();
  const int a = scene && mapped ? scene->FindAttribute(this->SceneView->GetAttribute()) : -1;
  this->CutoffUnit->setText(a >= 0 ? QString::fromStdString(scene->Attributes[a].Unit) : QString());
  this->CutoffLowEdit->setEnabled(mapped);
  this->CutoffHighEdit->setEnabled(mapped);
  this->ShowCutoffInFields();
}

void isrMainWindow::ShowCutoffInFields()
{
  const bool mapped = !this->SceneView->GetAttribute().empty();
  const auto shown = this->CutoffSlider->GetCutoff();
  // QString::number is locale-independent, as the parsing in ApplyCutoffFields.
  this->CutoffLowEdit->setText(mapped ? QString::number(shown[0], 'g', 6) : QString());
  this->CutoffHighEdit->setText(mapped ? QString::number(shown[1], 'g', 6) : QString());
}

void isrMainWindow::ApplySliderCutoff()
{
  const auto cutoff = this->CutoffSlider->GetCutoff();
  if (this->CutoffSlider->IsFullRange())
    this->SceneView->ClearCutoff();
  else
    this->SceneView->SetCutoff(cutoff[0], cutoff[1]);
  this->ShowCutoffInFields();
  this->Render();
}

void isrMainWindow::ApplyCutoffFields()
{
  bool lowOk = false, highOk = false;
  const double low = QLocale::c().toDouble(this->CutoffLowEdit->text().trimmed(), &lowOk);
  const double high = QLocale::c().toDouble(this->CutoffHighEdit->text().trimmed(), &highOk);
  if (!lowOk || !highOk || !std::isfinite(low) || !std::isfinite(high))
  {
    this->statusBar()->showMessage(
      tr("Shown: \"%1\" is not a number (write it as 0.25 or 2.5e-3)")
        .arg(!lowOk || !std::isfinite(low) ? this->CutoffLowEdit->text() : this->CutoffHighEdit->text()),
      8000);
    this->ShowCutoffInFields();
    return;
  }
  this->CutoffSlider->SetCutoff(low, high); // clamped into the colour range, ordered
  this->ApplySliderCutoff();
}

QSlider* isrMainWindow::MakeOpacitySlider(int element)
{
  auto* slider = new QSlider(Qt::Horizontal);
  const QString name = QString::fromStdString(this->SceneView->GetElementName(element));
  slider->setObjectName("opacity:" + name);
  slider->setRange(0, 100);
  slider->setPageStep(10);
  slider->setValue(static_cast<int>(std::lround(100 * this->SceneView->GetElementOpacity(element))));
  slider->setFixedWidth(64);
  auto tip = [=](int percent)
  {
    slider->setToolTip(
      tr("%1: opacity %2 % (drawn with order-independent transparency below 100 %)").arg(name).arg(percent));
  };
  tip(slider->value());
  connect(slider, &QSlider::valueChanged, this,
    [=](int percent)
    {
      tip(percent);
      this->SceneView->SetElementOpacity(element, percent / 100.0);
      this->Render();
    });
  return slider;
}

void isrMainWindow::OnElementChanged(QTreeWidgetItem* item, int column)
{
  const int element = this->ElementList->indexOfTopLevelItem(item);
  const bool checked = item->checkState(column) == Qt::Checked;
  if (column == VisibleColumn)
    this->SceneView->SetElementVisible(element, checked);
  else if (column == MappedColumn)
    this->SceneView->SetElementColorMapped(element, checked);
  else
    return;
  this->Render();
}
