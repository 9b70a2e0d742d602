#include "isrSettingsDialog.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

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
    auto* field = new QLineEdit(QString::fromStdString(option.Format(this->Options)), this);
    field->setToolTip(QString::fromStdString(option.Help));
    form->addRow(QString::fromStdString(option.Name), field);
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

void isrSettingsDialog::accept()
{
  vtkISRViewOptions edited = this->Options;
  for (const auto& [name, field] : this->Fields)
  {
    const std::string error = edited.Set(name, field->text().trimmed().toStdString());
    if (!error.empty())
    {
      this->Problem->setText(QString::fromStdString(error));
      field->setFocus();
      return;
    }
  }
  this->Options = edited;
  QDialog::accept();
}
