#pragma once
// Help > Plugins: every step plugin file the Studio found, whether it loaded
// (with its steps) or why not, and the directories searched.
#include "pipeline/PluginReport.h"
#include <QDialog>

class QTableWidget;

namespace sf::studio {

class PluginsDialog : public QDialog {
  Q_OBJECT
public:
  PluginsDialog(const PluginReport& report, QWidget* parent = nullptr);

  QTableWidget* table() const { return table_; }

private:
  void fillTable(const PluginReport& report);

  QTableWidget* table_;
};

}  // namespace sf::studio
