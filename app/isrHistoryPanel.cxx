#include "isrHistoryPanel.h"

#include "isrAnalysisSource.h"
#include "isrTimePlot.h"

#include "vtkISRCache.h"
#include "vtkISRPointHistory.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkChartXY.h"
#include "vtkDoubleArray.h"
#include "vtkPlot.h"
#include "vtkTable.h"
#include "vtkTimerLog.h"

#include <QLabel>
#include <QMetaObject>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtGlobal>

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
/// Distinct colours for the pins, in order (then repeated).
const QColor PinColors[] = { QColor(31, 119, 180), QColor(255, 127, 14), QColor(44, 160, 44),
  QColor(214, 39, 40), QColor(148, 103, 189), QColor(140, 86, 75), QColor(227, 119, 194),
  QColor(23, 190, 207) };
}

isrHistoryPanel::isrHistoryPanel(QWidget* parent)
  : QWidget(parent)
{
  this->Workers.setMaxThreadCount(1);
  auto* layout = new QVBoxLayout(this);
  this->Title = new QLabel(tr("Ctrl+click the model to pin a point"), this);
  this->Title->setWordWrap(true);
  layout->addWidget(this->Title);
  this->TimePlot = std::make_unique<isrTimePlot>(this);
  this->TimePlot->GetChart()->SetShowLegend(true);
  layout->addWidget(this->TimePlot->GetWidget(), 1);
  this->ClearButton = new QPushButton(tr("Clear Pins"), this);
  this->ClearButton->setObjectName("clearPins");
  connect(this->ClearButton, &QPushButton::clicked, this, &isrHistoryPanel::ClearPins);
  layout->addWidget(this->ClearButton);
}

isrHistoryPanel::~isrHistoryPanel()
{
  ++this->Generation;
  this->Workers.clear(); // the queued ones never start
  this->Workers.waitForDone();
}

void isrHistoryPanel::SetSource(
  const vtkISRScene* scene, std::shared_ptr<vtkISRCache> cache, int variant, const std::string& attribute)
{
  const std::string key = isrAnalysisSourceKey(scene, cache.get(), variant, attribute);
  if (key == this->SceneKey)
    return;
  const bool sameFolder = scene && this->HasScene && scene->Directory == this->Scene.Directory;
  this->SceneKey = key;
  this->HasScene = scene != nullptr;
  if (scene)
    this->Scene = *scene;
  this->Cache = scene ? std::move(cache) : nullptr;
  this->Variant = variant;
  this->Attribute = attribute;
  ++this->Generation;
  if (!sameFolder)
    this->Pins.clear();
  // The scene may have been read again with other elements: each pin's by its name.
  std::vector<Pin> kept;
  for (Pin& pin : this->Pins)
    if ((pin.Element = this->Scene.FindElement(pin.ElementName)) >= 0)
      kept.push_back(pin);
  this->Pins = std::move(kept);
  for (std::size_t p = 0; p < this->Pins.size(); ++p)
    this->Compute(p);
  this->Plot();
  emit this->PinsChanged();
}

void isrHistoryPanel::AddPin(const std::array<double, 3>& point, int element)
{
  if (!this->HasScene || element < 0 || element >= static_cast<int>(this->Scene.Elements.size()))
    return;
  Pin pin;
  pin.Point = point;
  pin.Element = element;
  pin.ElementName = this->Scene.Elements[element].Name;
  pin.Color = PinColors[this->Pins.size() % (sizeof(PinColors) / sizeof(PinColors[0]))];
  this->Pins.push_back(pin);
  this->Compute(this->Pins.size() - 1);
  this->Plot();
  emit this->PinsChanged();
}

void isrHistoryPanel::ClearPins()
{
  ++this->Generation;
  this->Pins.clear();
  this->Plot();
  emit this->PinsChanged();
}

void isrHistoryPanel::Compute(std::size_t index)
{
  Pin& pin = this->Pins[index];
  pin.Ready = false;
  pin.Values.clear();
  vtkISRPointHistory::Query query;
  query.Point = pin.Point;
  query.Variant = this->Variant;
  query.Elements = { pin.Element };
  query.Attribute = this->Attribute.empty() ? -1 : this->Scene.FindAttribute(this->Attribute);
  if (query.Attribute < 0)
  {
    pin.Ready = true; // nothing to plot: no reading
    return;
  }
  const unsigned generation = this->Generation;
  auto scene = std::make_shared<vtkISRScene>(this->Scene);
  auto cache = this->Cache;
  this->Workers.start(
    [this, index, query, generation, scene, cache]()
    {
      if (generation != this->Generation)
        return;
      const double start = vtkTimerLog::GetUniversalTime();
      std::vector<std::string> errors;
      std::vector<double> values;
      try
      {
        const auto rows = vtkISRPointHistory::Compute(
          *cache, *scene, query, errors, [this, generation] { return generation != this->Generation; });
        for (const auto& row : rows)
          values.push_back(row.Found ? row.Value : std::numeric_limits<double>::quiet_NaN());
      }
      catch (const std::exception& e)
      {
        // Nothing may leave a pool's task (Qt would end the program): the pin plots nothing.
        qWarning("isr-viewer: point history: %s", e.what());
        values.clear();
      }
      const double ms = 1000.0 * (vtkTimerLog::GetUniversalTime() - start);
      QMetaObject::invokeMethod(
        this,
        [this, index, generation, values, ms]()
        {
          if (generation != this->Generation || index >= this->Pins.size())
            return;
          this->Pins[index].Values = values;
          this->Pins[index].Ready = true;
          this->Pins[index].MillisecondsToCompute = ms;
          this->Plot();
          emit this->PinsChanged();
        },
        Qt::QueuedConnection);
    });
}

void isrHistoryPanel::SetCurrentTime(double time)
{
  if (time == this->CurrentTime)
    return;
  this->CurrentTime = time;
  this->Plot();
}

void isrHistoryPanel::Plot()
{
  this->TimePlot->GetChart()->ClearPlots();
  const int a = this->HasScene && !this->Attribute.empty() ? this->Scene.FindAttribute(this->Attribute) : -1;
  if (this->Pins.empty())
    this->Title->setText(tr("Ctrl+click the model to pin a point"));
  else if (a < 0)
    this->Title->setText(tr("Map an attribute to plot it at the pinned points"));
  else
  {
    const auto& attribute = this->Scene.Attributes[a];
    this->Title->setText(
      tr("%1%2 at the pinned points")
        .arg(QString::fromStdString(attribute.Name))
        .arg(attribute.Unit.empty() ? QString() : " (" + QString::fromStdString(attribute.Unit) + ")"));
  }
  const std::size_t steps = this->HasScene ? this->Scene.TimeSteps.size() : 0;
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> times;
  times->SetName("time");
  table->AddColumn(times);
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (std::size_t p = 0; p < this->Pins.size(); ++p)
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(("pin " + std::to_string(p + 1)).c_str());
    table->AddColumn(column);
  }
  table->SetNumberOfRows(static_cast<vtkIdType>(steps));
  for (std::size_t t = 0; t < steps; ++t)
  {
    table->SetValue(static_cast<vtkIdType>(t), 0, this->Scene.TimeSteps[t].Time);
    for (std::size_t p = 0; p < this->Pins.size(); ++p)
    {
      const Pin& pin = this->Pins[p];
      const double v =
        pin.Ready && t < pin.Values.size() ? pin.Values[t] : std::numeric_limits<double>::quiet_NaN();
      table->SetValue(static_cast<vtkIdType>(t), static_cast<vtkIdType>(p + 1), v);
      if (std::isfinite(v))
        low = std::min(low, v), high = std::max(high, v);
    }
  }
  for (std::size_t p = 0; p < this->Pins.size() && a >= 0; ++p)
  {
    if (!this->Pins[p].Ready)
      continue;
    vtkPlot* line = this->TimePlot->GetChart()->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, static_cast<vtkIdType>(p + 1));
    const QColor c = this->Pins[p].Color;
    line->SetColor(c.red(), c.green(), c.blue(), 255);
    line->SetWidth(2.0);
  }
  if (a >= 0 && std::isfinite(low) && steps > 0)
    this->TimePlot->MarkTime(this->CurrentTime, low, high);
  this->ClearButton->setEnabled(!this->Pins.empty());
  this->TimePlot->Finish(this->HasScene ? this->Scene.TimeUnit : std::string(), this->Attribute);
}
