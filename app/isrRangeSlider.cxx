#include "isrRangeSlider.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace
{
constexpr int HandleWidth = 8;
constexpr int BarHeight = 18;

QString Label(double value)
{
  return QString::number(value, 'g', 3);
}
}

isrRangeSlider::isrRangeSlider(QWidget* parent)
  : QWidget(parent)
{
  const vtkISRColorMaps::Registry registry;
  this->Map = registry.GetColorMaps().front();
  this->Scale = registry.GetScales().front();
  this->setMouseTracking(false);
  this->setFocusPolicy(Qt::StrongFocus);
  this->setToolTip(
    tr("Drag the handles to hide values outside them. Keys: Left/Right move the "
       "selected handle (Shift: faster), Home/End to the ends, Down/Up select the low/high handle"));
}

QSize isrRangeSlider::sizeHint() const
{
  return { 240, BarHeight + 34 };
}

QSize isrRangeSlider::minimumSizeHint() const
{
  return { 120, BarHeight + 34 };
}

void isrRangeSlider::SetColorMap(const vtkISRColorMaps::ColorMap& map)
{
  this->Map = map;
  this->update();
}

void isrRangeSlider::SetScale(const vtkISRColorMaps::Scale& scale)
{
  this->Scale = scale;
  this->update();
}

void isrRangeSlider::SetRange(double low, double high)
{
  if (!(low < high))
    high = low + 1.0;
  const bool wasFull = this->IsFullRange();
  this->Range = { { low, high } };
  if (wasFull)
    this->Cutoff = this->Range;
  else
    this->Cutoff = { { std::clamp(this->Cutoff[0], low, high), std::clamp(this->Cutoff[1], low, high) } };
  this->update();
}

void isrRangeSlider::SetCutoff(double low, double high)
{
  low = std::clamp(low, this->Range[0], this->Range[1]);
  high = std::clamp(high, this->Range[0], this->Range[1]);
  if (low > high)
    std::swap(low, high);
  this->Cutoff = { { low, high } };
  this->update();
}

bool isrRangeSlider::IsFullRange() const
{
  return this->Cutoff[0] <= this->Range[0] && this->Cutoff[1] >= this->Range[1];
}

double isrRangeSlider::PositionOf(double value) const
{
  return vtkISRColorMaps::ToPosition(this->Scale, value, this->Range[0], this->Range[1]);
}

double isrRangeSlider::ValueAt(double position) const
{
  if (position <= 0)
    return this->Range[0];
  if (position >= 1)
    return this->Range[1];
  double low = this->Range[0], high = this->Range[1];
  for (int i = 0; i < 60; ++i)
  {
    const double middle = 0.5 * (low + high);
    (this->PositionOf(middle) < position ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

QRect isrRangeSlider::Bar() const
{
  return { HandleWidth, 4, std::max(1, this->width() - 2 * HandleWidth), BarHeight };
}

double isrRangeSlider::PositionAtPixel(int x) const
{
  const QRect bar = this->Bar();
  return std::clamp(static_cast<double>(x - bar.left()) / bar.width(), 0.0, 1.0);
}

int isrRangeSlider::PixelAt(double position) const
{
  const QRect bar = this->Bar();
  return bar.left() + static_cast<int>(std::lround(position * bar.width()));
}

void isrRangeSlider::paintEvent(QPaintEvent*)
{
  QPainter painter(this);
  const QRect bar = this->Bar();
  const double low = this->PositionOf(this->Cutoff[0]), high = this->PositionOf(this->Cutoff[1]);
  for (int x = 0; x < bar.width(); ++x)
  {
    const double position = (x + 0.5) / bar.width();
    const auto rgb = vtkISRColorMaps::Evaluate(this->Map, position);
    QColor colour = QColor::fromRgbF(rgb[0], rgb[1], rgb[2]);
    if (position < low || position > high)
    {
      const int grey = qGray(colour.rgb());
      colour = QColor(grey, grey, grey).lighter(130);
    }
    painter.setPen(colour);
    painter.drawLine(bar.left() + x, bar.top(), bar.left() + x, bar.bottom());
  }
  painter.setPen(palette().color(QPalette::Mid));
  painter.drawRect(bar.adjusted(0, 0, -1, -1));

  // Ticks from the scale (decades for log), labelled below the bar.
  painter.setPen(palette().color(QPalette::WindowText));
  const QFontMetrics metrics(this->font());
  int lastLabelEnd = -1000;
  for (const double tick : vtkISRColorMaps::Ticks(this->Scale, this->Range[0], this->Range[1], 5))
  {
    const int x = this->PixelAt(this->PositionOf(tick));
    painter.drawLine(x, bar.bottom() + 1, x, bar.bottom() + 5);
    const QString text = Label(tick);
    const int width = metrics.horizontalAdvance(text);
    const int left = std::clamp(x - width / 2, 0, this->width() - width);
    if (left > lastLabelEnd + 4)
    {
      painter.drawText(left, bar.bottom() + 6 + metrics.ascent(), text);
      lastLabelEnd = left + width;
    }
  }

  // The handles; the selected one outlined in the highlight colour when keys reach it.
  for (int which = 0; which < 2; ++which)
  {
    const int x = this->PixelAt(which == 0 ? low : high);
    const QRect handle(x - HandleWidth / 2, bar.top() - 3, HandleWidth, bar.height() + 6);
    const bool keyed = this->hasFocus() && which == this->Selected;
    painter.setPen(keyed ? QPen(palette().color(QPalette::Highlight), 2) : QPen(QColor(40, 40, 40)));
    painter.setBrush(QColor(250, 250, 250));
    painter.drawRoundedRect(handle, 2, 2);
  }
}

void isrRangeSlider::mousePressEvent(QMouseEvent* event)
{
  const int x = event->pos().x();
  const int lowX = this->PixelAt(this->PositionOf(this->Cutoff[0]));
  const int highX = this->PixelAt(this->PositionOf(this->Cutoff[1]));
  // The nearer handle; on a tie the one that can move towards the press.
  this->Dragging = std::abs(x - lowX) < std::abs(x - highX)   ? 0
                   : std::abs(x - lowX) > std::abs(x - highX) ? 1
                                                              : (x < lowX ? 0 : 1);
  this->Selected = this->Dragging;
  this->mouseMoveEvent(event);
}

void isrRangeSlider::MoveHandle(int which, double position)
{
  auto cutoff = this->Cutoff;
  cutoff[which] = this->ValueAt(std::clamp(position, 0.0, 1.0));
  if (cutoff[0] > cutoff[1])
    cutoff[which] = cutoff[1 - which];
  if (cutoff != this->Cutoff)
  {
    this->Cutoff = cutoff;
    this->update();
    emit this->CutoffChanged(cutoff[0], cutoff[1]);
  }
}

void isrRangeSlider::keyPressEvent(QKeyEvent* event)
{
  const double step = event->modifiers() & Qt::ShiftModifier ? 0.1 : 0.01;
  const double at = this->PositionOf(this->Cutoff[this->Selected]);
  switch (event->key())
  {
    case Qt::Key_Left:
      this->MoveHandle(this->Selected, at - step);
      break;
    case Qt::Key_Right:
      this->MoveHandle(this->Selected, at + step);
      break;
    case Qt::Key_Home:
      this->MoveHandle(this->Selected, 0.0);
      break;
    case Qt::Key_End:
      this->MoveHandle(this->Selected, 1.0);
      break;
    case Qt::Key_Down:
      this->Selected = 0;
      this->update();
      break;
    case Qt::Key_Up:
      this->Selected = 1;
      this->update();
      break;
    default:
      QWidget::keyPressEvent(event);
  }
}

void isrRangeSlider::mouseMoveEvent(QMouseEvent* event)
{
  if (this->Dragging < 0)
    return;
  this->MoveHandle(this->Dragging, this->PositionAtPixel(event->pos().x()));
}

void isrRangeSlider::mouseReleaseEvent(QMouseEvent*)
{
  this->Dragging = -1;
}
