#include "isrSettingsDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>

namespace
{
/// Decimals that show the range's finest step without noise (0.05 needs 2; 1e7 needs 0).
int DecimalsFor(const vtkISROptionSchema::Option& schema)
{
  const double span = schema.Maximum - schema.Minimum;
  return span > 1000 ? 1 : span > 10 ? 2 : 3;
}
}

isrSettingsDialog::isrSettingsDialog(const vtkISRViewOptions& options, QWidget* parent)
  : QDialog(parent)
  , Options(options)
{
  this->setWindowTitle(tr("Settings"));
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  for (const auto& option : vtkISRViewOptions::Table())
  {
    if (!option.Setting)
      continue;
    Field field = this->MakeField(option);
    field.Widget->setToolTip(QString::fromStdString(option.Help));
    field.Widget->setObjectName(QString::fromStdString(option.Name));
    form->addRow(QString::fromStdString(option.Name), field.Widget);
    this->Fields[option.Name] = field;
  }
  layout->addLayout(form);
  this->Problem = new QLabel(this);
  this->Problem->setStyleSheet("color: #b00000");
  layout->addWidget(this->Problem);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &isrSettingsDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

isrSettingsDialog::Field isrSettingsDialog::MakeField(const vtkISRViewOptions::Option& option)
{
  using Type = vtkISROptionSchema::Type;
  const vtkISROptionSchema::Option& schema = *option.Schema;
  const QString unit = *schema.Unit ? QString(" ") + schema.Unit : QString();
  const std::string current = option.Format(this->Options);
  if (schema.Kind == Type::Bool)
  {
    auto* box = new QCheckBox(this);
    box->setChecked(current == "true");
    return { box, [box] { return std::string(box->isChecked() ? "true" : "false"); } };
  }
  if (schema.Kind == Type::Int)
  {
    auto* box = new QSpinBox(this);
    box->setRange(static_cast<int>(schema.Minimum), static_cast<int>(schema.Maximum));
    box->setSuffix(unit);
    box->setValue(std::stoi(current));
    return { box, [box] { return std::to_string(box->value()); } };
  }
  if (schema.Kind == Type::Double)
  {
    auto* box = new QDoubleSpinBox(this);
    box->setDecimals(DecimalsFor(schema));
    box->setRange(schema.Minimum, schema.Maximum);
    box->setSingleStep(schema.Maximum - schema.Minimum > 10 ? 1.0 : 0.05);
    box->setSuffix(unit);
    box->setValue(QLocale::c().toDouble(QString::fromStdString(current))); // the option's text: C locale
    // QString::number is locale-independent, as the option's parser.
    return { box, [box] { return QString::number(box->value(), 'g', 12).toStdString(); } };
  }
  if (schema.Kind == Type::Enum)
  {
    auto* box = new QComboBox(this);
    box->addItems(QString(schema.Choices).split(','));
    box->setCurrentText(QString::fromStdString(current));
    return { box, [box] { return box->currentText().toStdString(); } };
  }
  auto* line = new QLineEdit(QString::fromStdString(current), this);
  return { line, [line] { return line->text().trimmed().toStdString(); } };
}

QWidget* isrSettingsDialog::GetField(const std::string& name) const
{
  const auto found = this->Fields.find(name);
  return found == this->Fields.end() ? nullptr : found->second.Widget;
}

void isrSettingsDialog::accept()
{
  vtkISRViewOptions edited = this->Options;
  for (const auto& [name, field] : this->Fields)
  {
    const std::string error = edited.Set(name, field.Text());
    if (!error.empty())
    {
      this->Problem->setText(QString::fromStdString(error));
      field.Widget->setFocus();
      return;
    }
  }
  this->Options = edited;
  QDialog::accept();
}
