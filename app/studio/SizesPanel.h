#pragma once
// The sizes panel: every size the measure step gave the current scan (the
// numbers report.json and `shapefactor measure` of its body file give), with
// its unit, the height it was taken at and whether it came from the scan
// points. Copy puts the table on the clipboard as tab-separated text.
#include <QWidget>

class QLabel;
class QTableWidget;

namespace sf {
struct Measurements;
}

namespace sf::studio {

class StudioSession;

class SizesPanel : public QWidget {
  Q_OBJECT
public:
  explicit SizesPanel(StudioSession& session, QWidget* parent = nullptr);

  QTableWidget* table() const { return table_; }
  // The table as tab-separated text with a header row.
  QString tableText() const;

private:
  void refresh();
  void fill(const Measurements& m);

  StudioSession& session_;
  QLabel* status_;
  QTableWidget* table_;
};

}  // namespace sf::studio
