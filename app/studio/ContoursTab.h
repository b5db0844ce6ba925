#pragma once
// The resampled rings coloured by quality. Clicking a ring (or a row of the
// worst-rings table) highlights it and shows it as a polar plot.
#include "ViewTab.h"
#include "render/ContoursView.h"
#include <optional>

class QComboBox;
class QTableWidget;

namespace sf::studio {

class RingPlot;

class ContoursTab : public ViewTab {
  Q_OBJECT
public:
  explicit ContoursTab(QWidget* parent = nullptr);

  bool hasContent() const override;
  QString missingContentText() const override;
  void buildScene(vtkRenderer* renderer) const override;

  // Highlights the ring, fills the plot, selects its table row if listed.
  void selectRing(const render::RingRef& ring);
  std::optional<render::RingRef> selectedRing() const { return selected_; }
  // The ring whose samples are nearest to a widget position, if any is close.
  std::optional<render::RingRef> ringAt(QPoint position) const;
  RingPlot* plot() const { return plot_; }
  QTableWidget* worstRings() const { return worst_; }

protected:
  void scanChanged() override;

private:
  void fillWorstRings();

  QComboBox* field_;
  RingPlot* plot_;
  QTableWidget* worst_;
  std::optional<render::RingRef> selected_;
};

}  // namespace sf::studio
