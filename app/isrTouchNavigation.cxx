#include "isrTouchNavigation.h"

#include "vtkISRInteractorStyle.h"

#include <QTimer>
#include <QTouchEvent>
#include <QWidget>

#include <cmath>

isrTouchNavigation::isrTouchNavigation(QWidget* widget, vtkISRInteractorStyle* style, QObject* parent)
  : QObject(parent)
  , Widget(widget)
  , Style(style)
  , HoldTimer(new QTimer(this))
{
  widget->setAttribute(Qt::WA_AcceptTouchEvents);
  widget->installEventFilter(this);
  this->HoldTimer->setSingleShot(true);
  this->HoldTimer->setInterval(HoldMilliseconds);
  connect(this->HoldTimer, &QTimer::timeout, this,
    [this]
    {
      if (this->Current != Mode::Waiting)
        return;
      int x, y;
      this->ToDisplay(this->Start, x, y);
      this->Style->BeginGrab(x, y);
      this->Current = Mode::Grabbing;
    });
}

void isrTouchNavigation::ToDisplay(const QPointF& point, int& x, int& y) const
{
  const double ratio = this->Widget->devicePixelRatioF();
  x = static_cast<int>(std::lround(point.x() * ratio));
  y = static_cast<int>(std::lround((this->Widget->height() - point.y()) * ratio)) - 1;
}

void isrTouchNavigation::End()
{
  this->HoldTimer->stop();
  if (this->Current == Mode::Grabbing)
    this->Style->EndGrab();
  else if (this->Current == Mode::Pinching)
    this->Style->EndPinch();
  this->Current = Mode::None;
}

bool isrTouchNavigation::eventFilter(QObject* watched, QEvent* event)
{
  const auto type = event->type();
  if (watched != this->Widget || (type != QEvent::TouchBegin && type != QEvent::TouchUpdate &&
                                   type != QEvent::TouchEnd && type != QEvent::TouchCancel))
    return QObject::eventFilter(watched, event);
  auto* touch = static_cast<QTouchEvent*>(event);
  QList<QTouchEvent::TouchPoint> points;
  for (const auto& point : touch->touchPoints())
    if (point.state() != Qt::TouchPointReleased)
      points.append(point);
  if (type == QEvent::TouchEnd || type == QEvent::TouchCancel || points.isEmpty())
  {
    this->End();
    event->accept();
    return true;
  }

  if (points.size() >= 2)
  {
    const QPointF a = points[0].pos(), b = points[1].pos();
    const QPointF centre = 0.5 * (a + b);
    const double distance = std::max(1.0, std::hypot(a.x() - b.x(), a.y() - b.y()));
    int x, y;
    this->ToDisplay(centre, x, y);
    if (this->Current != Mode::Pinching)
    {
      this->End();
      this->Style->BeginPinch(x, y);
      this->PinchStartDistance = distance;
      this->Current = Mode::Pinching;
    }
    else
      this->Style->PinchTo(x, y, distance / this->PinchStartDistance);
    event->accept();
    return true;
  }

  const QPointF position = points[0].pos();
  int x, y;
  this->ToDisplay(position, x, y);
  switch (this->Current)
  {
    case Mode::None:
    case Mode::Pinching: // a finger lifted: start over with the one left
      this->End();
      this->Start = this->Last = position;
      this->Current = Mode::Waiting;
      this->HoldTimer->start();
      break;
    case Mode::Waiting:
      if (std::hypot(position.x() - this->Start.x(), position.y() - this->Start.y()) > HoldTolerance)
      {
        this->HoldTimer->stop();
        this->Current = Mode::Rotating;
        this->Style->BeginRotate(x, y);
        const double ratio = this->Widget->devicePixelRatioF();
        this->Style->Rotate(
          (position.x() - this->Start.x()) * ratio, -(position.y() - this->Start.y()) * ratio);
        this->Last = position;
      }
      break;
    case Mode::Rotating:
    {
      const double ratio = this->Widget->devicePixelRatioF();
      this->Style->Rotate((position.x() - this->Last.x()) * ratio, -(position.y() - this->Last.y()) * ratio);
      this->Last = position;
      break;
    }
    case Mode::Grabbing:
      this->Style->GrabTo(x, y);
      break;
  }
  event->accept();
  return true;
}
