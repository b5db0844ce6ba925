#pragma once
// One vertex of a shape-factor model as in the paper's figure 3 (Qt Charts):
// for size k, each population body's displacement of that vertex along the
// reference normal against the body's size g_k, with the model's fitted line
// y = (r_k . n) (g - g_ref,k) and the one-size R^2 in the title.
#include <QChartView>
#include <QList>
#include <QPointF>

class QChart;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace sf::studio {

struct VertexPlotData {
  int vertex = -1;
  QString size;            // the size's name, e.g. "bust"
  QList<QPointF> bodies;   // (g_k mm, displacement along the normal mm), one per body
  double slope = 0.0;      // r_k . n_ref, mm per mm
  double gRef = 0.0;       // reference size, mm
  double r2 = 0.0;         // one-size R^2 of the fit at this vertex
  double xMin = 0.0, xMax = 1.0;  // size range shown (population range if no bodies)
};

class VertexPlot : public QChartView {
  Q_OBJECT
public:
  explicit VertexPlot(QWidget* parent = nullptr);

  void setData(const VertexPlotData& data);
  void clearData();
  int bodyPointCount() const;
  QString titleText() const;

private:
  QChart* chart_;
  QScatterSeries* bodies_;
  QLineSeries* line_;
  QValueAxis* x_;
  QValueAxis* y_;
};

}  // namespace sf::studio
