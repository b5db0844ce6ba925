#include "SizesPanel.h"
#include "ScanEntry.h"
#include "StudioSession.h"
#include "core/Measurements.h"

#include <QApplication>
#include <QClipboard>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace sf::studio {
namespace {

enum Column { NameColumn, ValueColumn, UnitColumn, LevelColumn, SourceColumn, ColumnCount };

QTableWidgetItem* cell(const QString& text, bool number) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
  if (number) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

}  // namespace

SizesPanel::SizesPanel(StudioSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
  status_ = new QLabel;
  status_->setWordWrap(true);
  table_ = new QTableWidget(0, ColumnCount);
  table_->setObjectName("sizesTable");
  table_->setHorizontalHeaderLabels({tr("size"), tr("value"), tr("unit"), tr("at (mm)"), tr("from")});
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 4);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  auto* copy = new QPushButton(tr("Copy table"));
  copy->setToolTip(tr("Copy the sizes as tab-separated text (paste into a spreadsheet)"));
  connect(copy, &QPushButton::clicked, this, [this] { QApplication::clipboard()->setText(tableText()); });
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(status_);
  layout->addWidget(table_, 1);
  layout->addWidget(copy);
  connect(&session_, &StudioSession::currentChanged, this, &SizesPanel::refresh);
  connect(&session_, &StudioSession::scanUpdated, this, [this](int index) {
    if (index == session_.currentIndex()) refresh();
  });
  connect(&session_, &StudioSession::scansChanged, this, &SizesPanel::refresh);
  refresh();
}

void SizesPanel::refresh() {
  const ScanEntry* scan = session_.currentScan();
  if (!scan || !scan->state.measurements) {
    table_->setRowCount(0);
    status_->setText(scan ? tr("%1: not measured yet (run the pipeline to the measure step)")
                                .arg(scan->displayName())
                          : tr("No scan open."));
    return;
  }
  status_->setText(tr("%1: the sizes of its body file, as `shapefactor measure` reads them")
                       .arg(scan->displayName()));
  fill(*scan->state.measurements);
}

void SizesPanel::fill(const Measurements& m) {
  // Columns sized once for the whole table: ResizeToContents measures every
  // row again on each setItem (a tenth of a landmark drag's time).
  QHeaderView* header = table_->horizontalHeader();
  header->setSectionResizeMode(QHeaderView::Interactive);
  table_->setRowCount(int(m.values.size()));
  int row = 0;
  for (const auto& [name, value] : m.values) {
    const auto level = levelIsInformative(name) ? m.levels.find(name) : m.levels.end();
    table_->setItem(row, NameColumn, cell(QString::fromStdString(name), false));
    table_->setItem(row, ValueColumn, cell(QString::number(value, 'f', unitOf(name) == std::string("mm") ? 1 : 2), true));
    table_->setItem(row, UnitColumn, cell(unitOf(name), false));
    table_->setItem(row, LevelColumn, cell(level == m.levels.end() ? QString() : QString::number(level->second, 'f', 0), true));
    table_->setItem(row, SourceColumn, cell(m.fromScan.count(name) ? tr("points") : tr("mesh"), false));
    ++row;
  }
  header->setSectionResizeMode(QHeaderView::ResizeToContents);
}

QString SizesPanel::tableText() const {
  QStringList lines;
  QStringList header;
  for (int c = 0; c < ColumnCount; ++c) header << table_->horizontalHeaderItem(c)->text();
  lines << header.join('\t');
  for (int r = 0; r < table_->rowCount(); ++r) {
    QStringList cells;
    for (int c = 0; c < ColumnCount; ++c) cells << (table_->item(r, c) ? table_->item(r, c)->text() : QString());
    lines << cells.join('\t');
  }
  return lines.join('\n') + '\n';
}

}  // namespace sf::studio
