#pragma once
// One resampled ring as a polar plot (Qt Charts): radius of each of the N rays
// around the ring centre; rays without scan data (filled by interpolation)
// are marked separately from measured ones.
#include "core/RingStack.h"
#include <QChartView>

class QPolarChart;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace sf::studio {

class RingPlot : public QChartView {
  Q_OBJECT
public:
  explicit RingPlot(QWidget* parent = nullptr);

  // Shows `ring` of a part sliced along `axis`; `title` names it.
  void setRing(const Ring& ring, const Vec3& axis, const QString& title);
  void clearRing();
  int samplePointCount() const;  // rays on the radius curve (without the closing point)
  bool curveClosed() const;      // the curve returns to ray 0 after the last ray
  int filledPointCount() const;  // rays marked as empty/filled
  int measuredPointCount() const;

private:
  QPolarChart* chart_;
  QLineSeries* curve_;
  QScatterSeries* measured_;
  QScatterSeries* filled_;
  QValueAxis* angle_;
  QValueAxis* radius_;
};

}  // namespace sf::studio
