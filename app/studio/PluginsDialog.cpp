#include "PluginsDialog.h"

#include <QDialogButtonBox>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace sf::studio {
namespace {

QString joined(const std::vector<std::string>& items, const char* separator) {
  QStringList list;
  for (const std::string& item : items) list << QString::fromStdString(item);
  return list.join(separator);
}

QString summary(const PluginReport& report) {
  return QObject::tr("%1 loaded, %2 not loaded. Searched, in order:\n%3")
      .arg(report.count("loaded"))
      .arg(report.entries.size() - report.count("loaded"))
      .arg(report.searched.empty() ? QObject::tr("(no directories)") : joined(report.searched, "\n"));
}

}  // namespace

PluginsDialog::PluginsDialog(const PluginReport& report, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Plugins"));
  setObjectName("pluginsDialog");
  auto* layout = new QVBoxLayout(this);
  auto* header = new QLabel(summary(report));
  header->setObjectName("pluginsSummary");
  header->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(header);
  table_ = new QTableWidget(0, 5);
  table_->setObjectName("pluginsTable");
  table_->setHorizontalHeaderLabels({tr("file"), tr("plugin"), tr("version"), tr("status"),
                                     tr("steps / reason")});
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setStretchLastSection(true);
  fillTable(report);
  layout->addWidget(table_, 1);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  resize(820, 420);
}

void PluginsDialog::fillTable(const PluginReport& report) {
  for (const PluginReport::Entry& entry : report.entries) {
    const int row = table_->rowCount();
    table_->insertRow(row);
    const bool loaded = entry.status == "loaded";
    // Loaded: the steps it registered; otherwise why it was refused (and the
    // steps it tried to register, for duplicates).
    QString detail = loaded ? joined(entry.stepIds, ", ") : QString::fromStdString(entry.reason);
    if (!loaded && !entry.stepIds.empty()) detail += " (" + joined(entry.stepIds, ", ") + ")";
    const QString cells[] = {QFileInfo(QString::fromStdString(entry.file)).fileName(),
                             QString::fromStdString(entry.pluginId),
                             QString::fromStdString(entry.version),
                             QString::fromStdString(entry.status), detail};
    for (int column = 0; column < 5; ++column) {
      auto* item = new QTableWidgetItem(cells[column]);
      if (column == 0) item->setToolTip(QString::fromStdString(entry.file));
      if (!loaded) item->setForeground(QColor(0xb3, 0x59, 0x00));
      table_->setItem(row, column, item);
    }
  }
  table_->resizeColumnsToContents();
}

}  // namespace sf::studio
