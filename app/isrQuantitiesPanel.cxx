#include "isrQuantitiesPanel.h"

#include "isrAnalysisSource.h"

#include "vtkISRCache.h"
#include "vtkISRQuantitiesTable.h"
#include "vtkISRVesselQuantities.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkChartXY.h"
#include "vtkDoubleArray.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkTable.h"

#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMetaObject>
#include <QPushButton>
#include <QVBoxLayout>

#include <cmath>
#include <fstream>
#include <limits>

namespace
{
const char* const Powers[] = { "", "", "\u00b2", "\u00b3" };
}

isrQuantitiesPanel::isrQuantitiesPanel(QWidget* parent)
  : QWidget(parent)
{
  this->Workers.setMaxThreadCount(1);
  auto* layout = new QVBoxLayout(this);
  auto* row = new QHBoxLayout();
  this->QuantityBox = new QComboBox(this);
  this->QuantityBox->setObjectName("quantity");
  this->QuantityBox->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  connect(
    this->QuantityBox, QOverload<int>::of(&QComboBox::currentIndexChanged), this, &isrQuantitiesPanel::Plot);
  row->addWidget(this->QuantityBox, 1);
  this->ExportButton = new QPushButton(tr("Export CSV..."), this);
  this->ExportButton->setObjectName("exportQuantities");
  connect(this->ExportButton, &QPushButton::clicked, this,
    [this]()
    {
      const QString path =
        QFileDialog::getSaveFileName(this, tr("Export the quantities"), "quantities.csv", tr("CSV (*.csv)"));
      if (!path.isEmpty())
        if (const QString error = this->ExportCsv(path); !error.isEmpty())
          this->Status->setText(this->Note = error);
    });
  row->addWidget(this->ExportButton);
  layout->addLayout(row);
  this->Status = new QLabel(this);
  this->Status->setObjectName("quantitiesStatus");
  this->Status->setWordWrap(true);
  layout->addWidget(this->Status);
  this->TimePlot = std::make_unique<isrTimePlot>(this);
  layout->addWidget(this->TimePlot->GetWidget(), 1);
  this->FillQuantityBox();
}

isrQuantitiesPanel::~isrQuantitiesPanel()
{
  ++this->Generation;
  this->Workers.clear();
  this->Workers.waitForDone();
}

void isrQuantitiesPanel::SetSource(const vtkISRScene* scene, std::shared_ptr<vtkISRCache> cache, int variant)
{
  const std::string key = isrAnalysisSourceKey(scene, cache.get(), variant);
  if (key == this->SourceKey)
    return;
  this->SourceKey = key;
  this->HasScene = scene != nullptr;
  if (scene)
    this->Scene = *scene;
  this->Cache = scene ? std::move(cache) : nullptr;
  this->Variant = variant;
  ++this->Generation;
  this->Table = nullptr;
  this->Errors.clear();
  this->Stale = this->HasScene;
  this->FillQuantityBox();
  if (this->isVisible())
    this->Measure();
  else
    this->Plot();
}

void isrQuantitiesPanel::showEvent(QShowEvent* event)
{
  QWidget::showEvent(event);
  if (this->Stale)
    this->Measure();
}

void isrQuantitiesPanel::hideEvent(QHideEvent* event)
{
  QWidget::hideEvent(event);
  if (this->Table || !this->HasScene)
    return;
  // Hidden before the table arrived: the measurement stops at its next step, and starts again
  // when the panel shows.
  ++this->Generation;
  this->Stale = true;
}

void isrQuantitiesPanel::Measure()
{
  if (!this->HasScene)
    return;
  ++this->MeasurementsStarted;
  this->Stale = false;
  this->Note = tr("Measuring the vessel...");
  this->Plot();
  const unsigned generation = ++this->Generation;
  auto scene = std::make_shared<vtkISRScene>(this->Scene);
  auto cache = this->Cache;
  vtkISRVesselQuantities::Query query;
  query.Variant = this->Variant;
  this->Workers.start(
    [this, generation, scene, cache, query]()
    {
      std::vector<std::string> errors;
      vtkSmartPointer<vtkTable> table;
      const auto stale = [this, generation] { return generation != this->Generation; };
      const auto progress = [this, generation](double done)
      {
        QMetaObject::invokeMethod(
          this,
          [this, generation, done]()
          {
            if (generation == this->Generation)
              this->Status->setText(
                this->Note = tr("Measuring the vessel: %1 %").arg(static_cast<int>(100 * done)));
          },
          Qt::QueuedConnection);
      };
      try
      {
        const auto result = vtkISRVesselQuantities::Compute(*cache, *scene, query, errors, progress, stale);
        std::vector<int> attributes;
        for (int a = 0; a < static_cast<int>(scene->Attributes.size()); ++a)
          attributes.push_back(a);
        table = vtkISRQuantitiesTable::Make(*scene, result, attributes);
      }
      catch (const std::exception& e)
      {
        // Nothing may leave a pool's task (Qt would end the program): the reason is shown.
        errors.insert(errors.begin(), e.what());
      }
      QMetaObject::invokeMethod(
        this,
        [this, generation, table, errors]()
        {
          if (generation == this->Generation)
            this->Arrived(table, errors);
        },
        Qt::QueuedConnection);
    });
}

void isrQuantitiesPanel::Arrived(vtkSmartPointer<vtkTable> table, std::vector<std::string> errors)
{
  this->Table = table;
  this->Errors = std::move(errors);
  if (!this->Table && !this->Errors.empty())
    this->Note = tr("Not measured: %1").arg(QString::fromStdString(this->Errors.front()));
  else if (!this->Errors.empty())
    this->Note = tr("%n problem(s), the quantities that need those files are left out: %1", "",
      static_cast<int>(this->Errors.size()))
                   .arg(QString::fromStdString(this->Errors.front()));
  else
    this->Note.clear();
  this->Plot();
  emit this->Measured();
}

vtkTable* isrQuantitiesPanel::GetTable() const
{
  return this->Table;
}

QString isrQuantitiesPanel::ExportCsv(const QString& path) const
{
  if (!this->Table)
    return tr("Nothing measured yet to export");
  std::ofstream out(path.toStdString());
  if (out)
    vtkISRQuantitiesTable::WriteCsv(out, this->Table);
  if (!out || !out.flush())
    return tr("%1: cannot be written").arg(path);
  return QString();
}

void isrQuantitiesPanel::FillQuantityBox()
{
  const QString chosen = this->QuantityBox->currentData().toString();
  QSignalBlocker blocker(this->QuantityBox);
  this->QuantityBox->clear();
  for (const auto& quantity : vtkISRQuantitiesTable::Quantities())
    this->QuantityBox->addItem(QString::fromStdString(this->AxisTitle(quantity.Column)), quantity.Column);
  if (this->HasScene)
  {
    std::vector<int> attributes;
    for (int a = 0; a < static_cast<int>(this->Scene.Attributes.size()); ++a)
      attributes.push_back(a);
    for (const auto& column : vtkISRQuantitiesTable::SceneColumns(this->Scene, attributes))
    {
      const auto& attribute = this->Scene.Attributes[column.Attribute];
      this->QuantityBox->addItem(
        tr("%1: %2%3, mean and 5-95 %")
          .arg(QString::fromStdString(this->Scene.Elements[column.Element].Name))
          .arg(QString::fromStdString(attribute.Name))
          .arg(attribute.Unit.empty() ? QString() : " (" + QString::fromStdString(attribute.Unit) + ")"),
        QString::fromStdString(column.Name));
    }
  }
  const int again = this->QuantityBox->findData(chosen);
  this->QuantityBox->setCurrentIndex(std::max(0, again));
}

std::string isrQuantitiesPanel::AxisTitle(const std::string& column) const
{
  for (const auto& quantity : vtkISRQuantitiesTable::Quantities())
    if (column == quantity.Column)
    {
      const std::string unit = this->HasScene ? this->Scene.LengthUnit : std::string();
      if (quantity.LengthPower == 0)
        return quantity.Label;
      return std::string(quantity.Label) + " (" + (unit.empty() ? "length units" : unit) +
             Powers[quantity.LengthPower] + ")";
    }
  return this->QuantityBox->currentText().toStdString();
}

void isrQuantitiesPanel::Plot()
{
  this->TimePlot->GetChart()->ClearPlots();
  this->ExportButton->setEnabled(this->Table != nullptr);
  const std::string base = this->QuantityBox->currentData().toString().toStdString();
  std::vector<std::pair<std::string, bool>> lines; // column, dashed
  if (this->Table && this->Table->GetColumnByName(base.c_str()))
    lines.emplace_back(base, false);
  else if (this->Table && this->Table->GetColumnByName((base + ".mean").c_str()))
    lines = { { base + ".mean", false }, { base + ".p95", true }, { base + ".p05", true } };
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const auto& [column, dashed] : lines)
  {
    auto* values = vtkDoubleArray::SafeDownCast(this->Table->GetColumnByName(column.c_str()));
    for (vtkIdType r = 0; values && r < values->GetNumberOfValues(); ++r)
      if (std::isfinite(values->GetValue(r)))
        low = std::min(low, values->GetValue(r)), high = std::max(high, values->GetValue(r));
    vtkPlot* line = this->TimePlot->GetChart()->AddPlot(vtkChart::LINE);
    line->SetInputData(this->Table, "time", column);
    line->SetColor(31, 119, 180, 255);
    const std::string suffix = column.substr(column.size() - std::min<std::size_t>(column.size(), 4));
    line->SetLabel(suffix == "mean"   ? "mean"
                   : suffix == ".p95" ? "95th percentile"
                   : suffix == ".p05" ? "5th percentile"
                                      : "");
    line->SetWidth(dashed ? 1.0 : 2.0);
    if (dashed)
      line->GetPen()->SetLineType(vtkPen::DASH_LINE);
  }
  const bool measured = std::isfinite(low);
  QString status = this->Note;
  if (this->Table && !lines.empty() && !measured)
    status += (status.isEmpty() ? "" : "\n") +
              tr("%1: no value at any step of this variant (docs/quantities.md says when)")
                .arg(this->QuantityBox->currentText());
  this->Status->setText(status);
  if (measured)
    this->TimePlot->MarkTime(this->CurrentTime, low, high);
  // Which line is which when a statistic's band is drawn; beside the plot, not over a line.
  this->TimePlot->GetChart()->SetShowLegend(lines.size() > 1);
  this->TimePlot->Finish(this->HasScene ? this->Scene.TimeUnit : std::string(), this->AxisTitle(base));
}

void isrQuantitiesPanel::SetCurrentTime(double time)
{
  if (time == this->CurrentTime)
    return;
  this->CurrentTime = time;
  this->Plot();
}
