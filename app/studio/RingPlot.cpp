#include "RingPlot.h"

#include <QLineSeries>
#include <QPolarChart>
#include <QScatterSeries>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

namespace sf::studio {
namespace {

// Radius of a sample in the ring's plane (the component along the axis dropped).
double planarRadius(const Vec3& sample, const Vec3& centre, const Vec3& axis) {
  const Vec3 offset = sample - centre;
  return (offset - offset.dot(axis) * axis).norm();
}

}  // namespace

RingPlot::RingPlot(QWidget* parent) : QChartView(parent) {
  setObjectName("ringPlot");
  chart_ = new QPolarChart;
  curve_ = new QLineSeries;
  curve_->setName(tr("radius"));
  measured_ = new QScatterSeries;
  measured_->setName(tr("measured ray"));
  measured_->setMarkerSize(6);
  measured_->setColor(QColor(40, 100, 200));
  filled_ = new QScatterSeries;
  filled_->setName(tr("empty ray (interpolated)"));
  filled_->setMarkerSize(9);
  filled_->setColor(QColor(230, 90, 20));
  for (QAbstractSeries* series : std::initializer_list<QAbstractSeries*>{curve_, measured_, filled_})
    chart_->addSeries(series);
  angle_ = new QValueAxis;
  angle_->setRange(0, 360);
  angle_->setTickCount(9);
  angle_->setLabelFormat("%d");
  angle_->setTitleText(tr("ray angle, degrees (ray 0 at the top)"));
  radius_ = new QValueAxis;
  radius_->setLabelFormat("%d");
  radius_->setTitleText(tr("mm"));
  chart_->addAxis(angle_, QPolarChart::PolarOrientationAngular);
  chart_->addAxis(radius_, QPolarChart::PolarOrientationRadial);
  for (QAbstractSeries* series : chart_->series()) {
    series->attachAxis(angle_);
    series->attachAxis(radius_);
  }
  chart_->setTitle(tr("Click a ring in the view"));
  setChart(chart_);
  setRenderHint(QPainter::Antialiasing);
  setMinimumSize(260, 260);
}

void RingPlot::setRing(const Ring& ring, const Vec3& axis, const QString& title) {
  const int rays = int(ring.samples.size());
  QList<QPointF> curve, measured, filled;
  double maxRadius = 1.0;
  for (int k = 0; k < rays; ++k) {
    const double angle = 360.0 * k / rays;
    const double r = planarRadius(ring.samples[size_t(k)], ring.centre, axis.normalized());
    maxRadius = std::max(maxRadius, r);
    curve.append({angle, r});
    const bool isFilled = size_t(k) < ring.filled.size() && ring.filled[size_t(k)];
    (isFilled ? filled : measured).append({angle, r});
  }
  // Ray 0 again at 360 degrees: the curve closes between the last ray and the first.
  if (!curve.isEmpty()) curve.append({360.0, curve.first().y()});
  curve_->replace(curve);
  measured_->replace(measured);
  filled_->replace(filled);
  radius_->setRange(0, std::ceil(maxRadius * 1.1 / 10.0) * 10.0);
  chart_->setTitle(title);
}

void RingPlot::clearRing() {
  curve_->clear();
  measured_->clear();
  filled_->clear();
  chart_->setTitle(tr("Click a ring in the view"));
}

int RingPlot::samplePointCount() const { return std::max(int(curve_->count()) - 1, 0); }
bool RingPlot::curveClosed() const {
  const int n = int(curve_->count());
  return n > 1 && curve_->at(n - 1).y() == curve_->at(0).y() && curve_->at(n - 1).x() == 360.0;
}
int RingPlot::filledPointCount() const { return int(filled_->count()); }
int RingPlot::measuredPointCount() const { return int(measured_->count()); }

}  // namespace sf::studio
