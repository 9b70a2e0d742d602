#include "isrClipPanel.h"

#include "vtkISRSceneReader.h"
#include "vtkISRSceneView.h"

#include "vtkBoundingBox.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkImplicitPlaneRepresentation.h"
#include "vtkImplicitPlaneWidget2.h"
#include "vtkMath.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

#include <QCheckBox>
#include <QDoubleValidator>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>
#include <stdexcept>

namespace
{
constexpr int SliderHalfRange = 500; ///< the slider spans the model's diagonal in 1000 steps

QString Describe(const vtkISRClipPlane& plane, int index)
{
  return QObject::tr("Plane %1: keeps the side of (%2, %3, %4)")
    .arg(index + 1)
    .arg(plane.Normal[0], 0, 'g', 3)
    .arg(plane.Normal[1], 0, 'g', 3)
    .arg(plane.Normal[2], 0, 'g', 3);
}
}

isrClipPanel::isrClipPanel(vtkISRSceneView* view, std::function<void()> render, QWidget* parent)
  : QWidget(parent)
  , View(view)
  , Render(std::move(render))
{
  auto* layout = new QVBoxLayout(this);
  this->List = new QListWidget(this);
  this->List->setObjectName("clipPlaneList");
  this->List->setMaximumHeight(90);
  this->List->setToolTip(
    tr("Up to %1 planes; each keeps the side its normal points to").arg(vtkISRClipPlane::MaximumCount));
  layout->addWidget(this->List);
  auto* buttons = new QHBoxLayout;
  auto* add = new QPushButton(tr("Add"), this);
  add->setObjectName("addClipPlane");
  add->setToolTip(tr("A plane through the middle of the model, cutting away the half facing you"));
  this->Remove = new QPushButton(tr("Remove"), this);
  this->Remove->setObjectName("removeClipPlane");
  buttons->addWidget(add);
  buttons->addWidget(this->Remove);
  layout->addLayout(buttons);
  connect(add, &QPushButton::clicked, this, &isrClipPanel::AddPlane);
  connect(this->Remove, &QPushButton::clicked, this, &isrClipPanel::RemoveSelected);
  this->BuildFields();
  this->Caps = new QCheckBox(tr("Fill the cuts of closed elements"), this);
  this->Caps->setObjectName("clipCaps");
  layout->addWidget(this->Caps);
  connect(this->Caps, &QCheckBox::toggled, this,
    [this](bool on)
    {
      if (this->Showing)
        return;
      this->View->SetClipCaps(on);
      this->Render();
    });
  layout->addWidget(new QLabel(tr("Cut by the planes:"), this));
  this->Elements = new QListWidget(this);
  this->Elements->setObjectName("clipElements");
  this->Elements->setMaximumHeight(100);
  layout->addWidget(this->Elements);
  connect(this->Elements, &QListWidget::itemChanged, this,
    [this](QListWidgetItem* item)
    {
      if (this->Showing)
        return;
      const int element = this->Elements->row(item);
      this->View->SetElementClipMask(element, item->checkState() == Qt::Checked ? ~0u : 0u);
      this->Render();
    });
  this->Handle = new QCheckBox(tr("Handle in the view"), this);
  this->Handle->setObjectName("clipHandle");
  this->Handle->setToolTip(tr("Drag the plane to move it, its arrow to turn it"));
  layout->addWidget(this->Handle);
  connect(this->Handle, &QCheckBox::toggled, this,
    [this]
    {
      this->PlaceHandle();
      this->Render();
    });
  layout->addStretch(1);
  this->setMaximumWidth(340);
  connect(this->List, &QListWidget::currentRowChanged, this, [this] { this->ShowSelected(); });

  this->WidgetObserver->SetClientData(this);
  this->WidgetObserver->SetCallback(
    [](vtkObject*, unsigned long, void* self, void*) { static_cast<isrClipPanel*>(self)->HandleMoved(); });
  this->Widget->AddObserver(vtkCommand::InteractionEvent, this->WidgetObserver);
  this->Refresh();
}

isrClipPanel::~isrClipPanel()
{
  this->Widget->Off();
  this->Widget->SetInteractor(nullptr);
}

void isrClipPanel::BuildFields()
{
  auto* form = new QFormLayout;
  const char* names[6] = { "clipOriginX", "clipOriginY", "clipOriginZ", "clipNormalX", "clipNormalY",
    "clipNormalZ" };
  for (int i = 0; i < 6; ++i)
  {
    // Text fields, not spin boxes: coordinates far from the origin need many digits, and a spin
    // box as wide as its range would crowd the view.
    auto* field = new QLineEdit(this);
    field->setObjectName(names[i]);
    field->setValidator(new QDoubleValidator(field));
    field->setMinimumWidth(60);
    connect(field, &QLineEdit::editingFinished, this, [this] { this->FieldsChanged(); });
    this->Fields[i] = field;
  }
  for (int row = 0; row < 2; ++row)
  {
    auto* line = new QHBoxLayout;
    for (int c = 0; c < 3; ++c)
      line->addWidget(this->Fields[3 * row + c]);
    form->addRow(row == 0 ? tr("Origin") : tr("Normal"), line);
  }
  this->Offset = new QSlider(Qt::Horizontal, this);
  this->Offset->setObjectName("clipOffset");
  this->Offset->setRange(-SliderHalfRange, SliderHalfRange);
  this->Offset->setToolTip(tr("Moves the selected plane along its normal across the model"));
  connect(this->Offset, &QSlider::valueChanged, this, &isrClipPanel::SliderMoved);
  form->addRow(tr("Position"), this->Offset);
  static_cast<QVBoxLayout*>(this->layout())->addLayout(form);
}

void isrClipPanel::SetInteractor(vtkRenderWindowInteractor* interactor)
{
  this->Widget->SetInteractor(interactor);
  this->Widget->SetCurrentRenderer(this->View->GetRenderer());
}

int isrClipPanel::GetSelected() const
{
  return this->List->currentRow();
}

std::array<double, 6> isrClipPanel::Bounds() const
{
  std::array<double, 6> bounds{ { -1, 1, -1, 1, -1, 1 } };
  if (vtkISRSceneReader* reader = this->View->GetReader())
    reader->GetSeriesBounds(bounds.data());
  return bounds;
}

void isrClipPanel::Refresh()
{
  this->Showing = true;
  const auto& planes = this->View->GetClipPlanes();
  const int keep = std::min(std::max(this->List->currentRow(), 0), static_cast<int>(planes.size()) - 1);
  this->List->clear();
  for (std::size_t i = 0; i < planes.size(); ++i)
    this->List->addItem(Describe(planes[i], static_cast<int>(i)));
  this->Caps->setChecked(this->View->GetClipCaps());
  this->Elements->clear();
  for (int e = 0; e < this->View->GetNumberOfElements(); ++e)
  {
    auto* item = new QListWidgetItem(QString::fromStdString(this->View->GetElementName(e)), this->Elements);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(this->View->GetElementClipMask(e) != 0 ? Qt::Checked : Qt::Unchecked);
  }
  this->Showing = false;
  this->List->setCurrentRow(keep);
  this->ShowSelected();
}

void isrClipPanel::ShowSelected()
{
  const auto& planes = this->View->GetClipPlanes();
  const int selected = this->GetSelected();
  const bool any = selected >= 0 && selected < static_cast<int>(planes.size());
  this->Showing = true;
  for (auto* field : this->Fields)
    field->setEnabled(any);
  this->Offset->setEnabled(any);
  this->Remove->setEnabled(any);
  if (any)
  {
    const auto& plane = planes[selected];
    for (int c = 0; c < 3; ++c)
    {
      this->Fields[c]->setText(QString::number(plane.Origin[c], 'g', 9));
      this->Fields[3 + c]->setText(QString::number(plane.Normal[c], 'g', 9));
    }
    const auto bounds = this->Bounds();
    vtkBoundingBox box(bounds.data());
    double centre[3];
    box.GetCenter(centre);
    const auto e = plane.Equation();
    const double along = e[0] * centre[0] + e[1] * centre[1] + e[2] * centre[2] + e[3];
    const double diagonal = std::max(box.GetDiagonalLength(), 1e-300);
    this->Offset->setValue(static_cast<int>(std::lround(-along / diagonal * 2 * SliderHalfRange)));
  }
  this->Showing = false;
  this->PlaceHandle();
}

void isrClipPanel::Commit(const std::vector<vtkISRClipPlane>& planes)
{
  try
  {
    this->View->SetClipPlanes(planes);
  }
  catch (const std::exception& error)
  {
    QMessageBox::warning(this, tr("Clip planes"), QString::fromStdString(error.what()));
  }
  const int selected = this->GetSelected();
  this->Showing = true;
  const auto& shown = this->View->GetClipPlanes();
  for (int i = 0; i < this->List->count() && i < static_cast<int>(shown.size()); ++i)
    this->List->item(i)->setText(Describe(shown[i], i));
  this->Showing = false;
  if (selected >= 0)
    this->ShowSelected();
  this->Render();
}

void isrClipPanel::AddPlane()
{
  auto planes = this->View->GetClipPlanes();
  if (planes.size() >= static_cast<std::size_t>(vtkISRClipPlane::MaximumCount))
  {
    QMessageBox::information(
      this, tr("Clip planes"), tr("At most %1 clip planes").arg(vtkISRClipPlane::MaximumCount));
    return;
  }
  vtkISRClipPlane plane;
  const auto bounds = this->Bounds();
  vtkBoundingBox(bounds.data()).GetCenter(plane.Origin.data());
  // Facing away from the camera: the half between the middle and the viewer is cut away.
  if (vtkRenderer* renderer = this->View->GetRenderer())
    renderer->GetActiveCamera()->GetDirectionOfProjection(plane.Normal.data());
  planes.push_back(plane);
  this->View->SetClipPlanes(planes);
  this->Refresh();
  this->List->setCurrentRow(static_cast<int>(planes.size()) - 1);
  this->Render();
}

void isrClipPanel::RemoveSelected()
{
  auto planes = this->View->GetClipPlanes();
  const int selected = this->GetSelected();
  if (selected < 0 || selected >= static_cast<int>(planes.size()))
    return;
  planes.erase(planes.begin() + selected);
  this->View->SetClipPlanes(planes);
  this->Refresh();
  this->Render();
}

void isrClipPanel::FieldsChanged()
{
  auto planes = this->View->GetClipPlanes();
  const int selected = this->GetSelected();
  if (this->Showing || selected < 0 || selected >= static_cast<int>(planes.size()))
    return;
  for (int c = 0; c < 3; ++c)
  {
    bool read = true;
    planes[selected].Origin[c] = this->Fields[c]->text().toDouble(&read);
    bool normal = true;
    planes[selected].Normal[c] = this->Fields[3 + c]->text().toDouble(&normal);
    if (!read || !normal)
      return; // the validator lets partial text through while typing
  }
  this->Commit(planes);
}

void isrClipPanel::SliderMoved(int value)
{
  auto planes = this->View->GetClipPlanes();
  const int selected = this->GetSelected();
  if (this->Showing || selected < 0 || selected >= static_cast<int>(planes.size()))
    return;
  // The plane's signed distance from the model's centre follows the slider; only the origin's
  // component along the normal changes.
  const auto bounds = this->Bounds();
  vtkBoundingBox box(bounds.data());
  double centre[3];
  box.GetCenter(centre);
  auto& plane = planes[selected];
  const auto e = plane.Equation();
  const double now = -(e[0] * centre[0] + e[1] * centre[1] + e[2] * centre[2] + e[3]);
  const double wanted = value * box.GetDiagonalLength() / (2 * SliderHalfRange);
  for (int c = 0; c < 3; ++c)
    plane.Origin[c] += (wanted - now) * e[c];
  this->Commit(planes);
}

void isrClipPanel::PlaceHandle()
{
  const auto& planes = this->View->GetClipPlanes();
  const int selected = this->GetSelected();
  const bool show = this->Handle->isChecked() && selected >= 0 &&
                    selected < static_cast<int>(planes.size()) && this->Widget->GetInteractor();
  if (!show)
  {
    this->Widget->Off();
    return;
  }
  auto* representation = vtkImplicitPlaneRepresentation::SafeDownCast(this->Widget->GetRepresentation());
  if (!representation)
  {
    this->Widget->CreateDefaultRepresentation();
    representation = vtkImplicitPlaneRepresentation::SafeDownCast(this->Widget->GetRepresentation());
    representation->SetDrawPlane(true);
    representation->SetOutlineTranslation(false);
    representation->SetScaleEnabled(false);
    representation->SetPlaceFactor(1.05);
  }
  auto bounds = this->Bounds();
  representation->PlaceWidget(bounds.data());
  representation->SetOrigin(const_cast<double*>(planes[selected].Origin.data()));
  representation->SetNormal(const_cast<double*>(planes[selected].Normal.data()));
  this->Widget->SetCurrentRenderer(this->View->GetRenderer());
  this->Widget->On();
}

void isrClipPanel::HandleMoved()
{
  auto* representation = vtkImplicitPlaneRepresentation::SafeDownCast(this->Widget->GetRepresentation());
  auto planes = this->View->GetClipPlanes();
  const int selected = this->GetSelected();
  if (!representation || selected < 0 || selected >= static_cast<int>(planes.size()))
    return;
  representation->GetOrigin(planes[selected].Origin.data());
  representation->GetNormal(planes[selected].Normal.data());
  this->View->SetClipPlanes(planes);
  // The fields follow the handle without sending the plane back.
  this->Showing = true;
  for (int c = 0; c < 3; ++c)
  {
    this->Fields[c]->setText(QString::number(planes[selected].Origin[c], 'g', 9));
    this->Fields[3 + c]->setText(QString::number(planes[selected].Normal[c], 'g', 9));
  }
  this->List->item(selected)->setText(Describe(planes[selected], selected));
  this->Showing = false;
  this->Render();
}
