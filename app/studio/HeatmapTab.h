#pragma once
// A per-vertex field on a body mesh: with a shape-factor model its factor
// fields on the reference body (|r_k|, r_k along the normal, R^2, residual
// RMS); without one the current body's fit error against its scan
// (VertexFitError.h). A colour-map choice overrides the default (Viridis for
// unsigned fields, diverging for signed ones). With a model, clicking the body
// plots the picked vertex's (g_k, v_i) pairs over the session's processed
// bodies with the fitted line (VertexPlot.h).
#include "ViewTab.h"
#include "render/ColorMap.h"
#include <QPoint>
#include <memory>

class QComboBox;
class QLabel;
template <typename T> class QFutureWatcher;

namespace sf::shapefactor {
class Model;
}

namespace sf::studio {

class StudioSession;
class VertexPlot;

class HeatmapTab : public ViewTab {
  Q_OBJECT
public:
  explicit HeatmapTab(QWidget* parent = nullptr);

  void setModel(std::shared_ptr<const shapefactor::Model> model);
  // The population whose processed bodies the vertex plot shows.
  void setSession(const StudioSession* session) { session_ = session; }
  QComboBox* field() const { return field_; }
  QComboBox* colorMapChoice() const { return colorMap_; }
  // The colour map used for the current field (the user's choice or the default).
  render::ColorMapKind colorMapKind() const;

  // The model vertex under a widget position (-1: none, or no model shown).
  int vertexAt(QPoint position) const;
  // Plots vertex `vertex` (-1 clears); the size is the field's, else the first.
  void selectVertex(int vertex);
  int selectedVertex() const { return selected_; }
  int vertexPlotPointCount() const;
  QString vertexPlotTitle() const;
  QString vertexPlotNote() const;
  // Whether the current body's fit error is being computed (the view shows
  // it when done; the GUI does not wait).
  bool computingFitError() const;
  bool hasContent() const override;
  void completeContent() override;
  QString missingContentText() const override;
  void buildScene(vtkRenderer* renderer) const override;

protected:
  // Also re-plots the selected vertex: the session's bodies may have changed.
  void scanChanged() override;

private:
  void fillFields();
  std::vector<float> modelField(const QString& id, QString& title, QString& unit) const;
  bool showsModel() const;
  std::string plottedSize() const;
  bool showsFitError() const;
  // The fit error is shown but not known yet for the current body.
  bool needsFitError() const;
  // Starts the fit error of the current body in the background, once per state.
  void startFitError();
  void fitErrorDone();

  QComboBox* field_;
  QComboBox* colorMap_;
  VertexPlot* plot_;
  QLabel* plotNote_;
  std::shared_ptr<const shapefactor::Model> model_;
  const StudioSession* session_ = nullptr;
  int selected_ = -1;
  QFutureWatcher<std::vector<float>>* fitErrorJob_;
  uint64_t fitErrorStamp_ = 0;  // the state the last job measured
  bool fitErrorPending_ = false;
};

}  // namespace sf::studio
