#include "VertexPlot.h"

#include "core/Measurements.h"
#include <QChart>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>
#include <algorithm>

namespace sf::studio {

VertexPlot::VertexPlot(QWidget* parent) : QChartView(parent) {
  setObjectName("vertexPlot");
  chart_ = new QChart;
  bodies_ = new QScatterSeries;
  bodies_->setName(tr("population bodies"));
  bodies_->setMarkerSize(8);
  bodies_->setColor(QColor(40, 100, 200));
  line_ = new QLineSeries;
  line_->setName(tr("model fit"));
  line_->setColor(QColor(200, 40, 40));
  chart_->addSeries(bodies_);
  chart_->addSeries(line_);
  x_ = new QValueAxis;
  x_->setLabelFormat("%d");
  y_ = new QValueAxis;
  y_->setLabelFormat("%.1f");
  y_->setTitleText(tr("displacement along the normal, mm"));
  chart_->addAxis(x_, Qt::AlignBottom);
  chart_->addAxis(y_, Qt::AlignLeft);
  for (QAbstractSeries* series : chart_->series()) {
    series->attachAxis(x_);
    series->attachAxis(y_);
  }
  setChart(chart_);
  setRenderHint(QPainter::Antialiasing);
  setMinimumSize(260, 260);
  clearData();
}

void VertexPlot::setData(const VertexPlotData& data) {
  bodies_->replace(data.bodies);
  const auto lineAt = [&](double g) { return QPointF(g, data.slope * (g - data.gRef)); };
  line_->replace(QList<QPointF>{lineAt(data.xMin), lineAt(data.xMax)});
  double lo = std::min(line_->at(0).y(), line_->at(1).y());
  double hi = std::max(line_->at(0).y(), line_->at(1).y());
  for (const QPointF& p : data.bodies) lo = std::min(lo, p.y()), hi = std::max(hi, p.y());
  const double margin = std::max(0.5, 0.08 * (hi - lo));
  y_->setRange(lo - margin, hi + margin);
  const double xMargin = std::max(1.0, 0.04 * (data.xMax - data.xMin));
  x_->setRange(data.xMin - xMargin, data.xMax + xMargin);
  const QString unit = unitOf(data.size.toStdString());
  x_->setTitleText(tr("%1, %2").arg(data.size, unit));
  chart_->setTitle(tr("vertex %1, %2: R² = %3, slope %4 mm/%5")
                       .arg(data.vertex)
                       .arg(data.size)
                       .arg(data.r2, 0, 'f', 3)
                       .arg(data.slope, 0, 'f', 3)
                       .arg(unit));
}

void VertexPlot::clearData() {
  bodies_->clear();
  line_->clear();
  x_->setRange(0, 1);
  y_->setRange(-1, 1);
  chart_->setTitle(tr("Click the body to plot a vertex"));
}

int VertexPlot::bodyPointCount() const { return int(bodies_->count()); }

QString VertexPlot::titleText() const { return chart_->title(); }

}  // namespace sf::studio
