#include "isrExportDialog.h"

#include "vtkISRFrameOutput.h"
#include "vtkISROptionSchema.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

#include <stdexcept>

namespace
{
bool IsMovie(const QString& path)
{
  return vtkISRFrameOutput::IsMovieName(path.toStdString());
}
}

isrExportDialog::isrExportDialog(
  const Request& initial, const std::vector<long long>& indices, const QStringList& labels, QWidget* parent)
  : QDialog(parent)
  , Indices(indices)
{
  this->setWindowTitle(tr("Export Animation"));
  auto* form = new QFormLayout;
  auto* pathRow = new QHBoxLayout;
  this->PathEdit = new QLineEdit(initial.Path);
  this->PathEdit->setObjectName("path");
  this->PathEdit->setMinimumWidth(360);
  this->PathEdit->setToolTip(tr("A movie (.mp4, .avi, .ogv) or an image series (.png, .jpg)"));
  auto* browse = new QPushButton(tr("Browse..."));
  connect(browse, &QPushButton::clicked, this, &isrExportDialog::Browse);
  pathRow->addWidget(this->PathEdit);
  pathRow->addWidget(browse);
  form->addRow(tr("Save to"), pathRow);

  this->FirstBox = new QComboBox;
  this->LastBox = new QComboBox;
  this->FirstBox->setObjectName("first");
  this->LastBox->setObjectName("last");
  this->FirstBox->addItems(labels);
  this->LastBox->addItems(labels);
  this->LastBox->setCurrentIndex(labels.size() - 1);
  form->addRow(tr("From time step"), this->FirstBox);
  form->addRow(tr("To time step"), this->LastBox);
  this->StrideBox = new QSpinBox;
  this->StrideBox->setObjectName("stride");
  this->StrideBox->setRange(1, 1000);
  this->StrideBox->setValue(initial.Range.Stride);
  form->addRow(tr("Every"), this->StrideBox);

  namespace schema = vtkISROptionSchema;
  this->RateBox = new QSpinBox;
  this->RateBox->setObjectName("fps");
  this->RateBox->setRange(static_cast<int>(schema::fps::Minimum), static_cast<int>(schema::fps::Maximum));
  this->RateBox->setValue(initial.FramesPerSecond);
  this->RateBox->setSuffix(tr(" frames/s"));
  form->addRow(tr("Rate"), this->RateBox);
  this->OrbitBox = new QDoubleSpinBox;
  this->OrbitBox->setObjectName("orbit");
  this->OrbitBox->setRange(schema::orbit::Minimum, schema::orbit::Maximum);
  this->OrbitBox->setValue(initial.Orbit);
  this->OrbitBox->setSuffix(tr(" degrees"));
  this->OrbitBox->setToolTip(tr("Turn the camera about the model over the animation (360: one loop)"));
  form->addRow(tr("Orbit"), this->OrbitBox);

  auto* sizeRow = new QHBoxLayout;
  this->WidthBox = new QSpinBox;
  this->HeightBox = new QSpinBox;
  this->WidthBox->setObjectName("width");
  this->HeightBox->setObjectName("height");
  for (QSpinBox* box : { this->WidthBox, this->HeightBox })
  {
    box->setRange(16, 8192);
    box->setSuffix(tr(" px"));
    sizeRow->addWidget(box);
  }
  this->WidthBox->setValue(initial.Width);
  this->HeightBox->setValue(initial.Height);
  form->addRow(tr("Size"), sizeRow);
  this->TransparentBox = new QCheckBox(tr("Transparent background (PNG series)"));
  this->TransparentBox->setObjectName("transparent");
  this->TransparentBox->setChecked(initial.Transparent);
  form->addRow(QString(), this->TransparentBox);

  this->Problem = new QLabel;
  this->Problem->setObjectName("problem");
  this->Problem->setWordWrap(true);
  this->Problem->setStyleSheet("color: #b00020");
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
  connect(buttons, &QDialogButtonBox::accepted, this, &isrExportDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &isrExportDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(this->Problem);
  layout->addWidget(buttons);
}

isrExportDialog::Request isrExportDialog::GetRequest() const
{
  Request request;
  request.Path = this->PathEdit->text().trimmed();
  if (!IsMovie(request.Path))
    request.Path = WithFrameField(request.Path);
  const int first = this->FirstBox->currentIndex(), last = this->LastBox->currentIndex();
  request.Range.HasFirst = first >= 0 && first < static_cast<int>(this->Indices.size());
  request.Range.HasLast = last >= 0 && last < static_cast<int>(this->Indices.size());
  request.Range.First = request.Range.HasFirst ? this->Indices[first] : 0;
  request.Range.Last = request.Range.HasLast ? this->Indices[last] : 0;
  request.Range.Stride = this->StrideBox->value();
  request.FramesPerSecond = this->RateBox->value();
  request.Orbit = this->OrbitBox->value();
  request.Width = this->WidthBox->value();
  request.Height = this->HeightBox->value();
  request.Transparent = this->TransparentBox->isChecked();
  return request;
}

QString isrExportDialog::WithFrameField(const QString& path)
{
  if (path.isEmpty() || path.contains('%'))
    return path;
  const QFileInfo info(path);
  const QString suffix = info.suffix();
  if (suffix.isEmpty())
    return path;
  return path.left(path.size() - suffix.size() - 1) + "_%04d." + suffix;
}

vtkISRFrameOutput::Settings isrExportDialog::OutputSettings(const Request& request)
{
  vtkISRFrameOutput::Settings settings;
  settings.Type = IsMovie(request.Path) ? vtkISRFrameOutput::Kind::Movie : vtkISRFrameOutput::Kind::Series;
  settings.Path = request.Path.toStdString();
  settings.FramesPerSecond = request.FramesPerSecond;
  settings.Width = request.Width;
  settings.Height = request.Height;
  settings.Transparent = request.Transparent;
  return settings;
}

QString isrExportDialog::Check(const Request& request, const std::vector<long long>& indices)
{
  if (const std::string error = vtkISRFrameOutput::Check(OutputSettings(request)); !error.empty())
    return QString::fromStdString(error);
  try
  {
    vtkISRAnimationPlan::Frames(indices, request.Range, request.Orbit);
  }
  catch (const std::runtime_error& error)
  {
    return QString::fromStdString(error.what());
  }
  return QString();
}

void isrExportDialog::accept()
{
  const QString problem = Check(this->GetRequest(), this->Indices);
  this->Problem->setText(problem);
  if (problem.isEmpty())
    QDialog::accept();
}

void isrExportDialog::Browse()
{
  const QString path = QFileDialog::getSaveFileName(this, tr("Export the animation to"),
    this->PathEdit->text(), tr("Movies (*.mp4 *.avi *.ogv);;Image series (*.png *.jpg)"));
  if (!path.isEmpty())
    this->PathEdit->setText(path);
}
