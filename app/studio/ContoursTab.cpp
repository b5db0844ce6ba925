#include "ContoursTab.h"

#include "RingPlot.h"
#include "ScanEntry.h"
#include "VtkView.h"
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <vtkRenderWindow.h>

namespace sf::studio {
namespace {

constexpr int kWorstRingRows = 25;
constexpr int kPickRadiusPx = 12;

struct RankedRing {
  render::RingRef ref;
  float badness;
};

std::vector<RankedRing> rankRings(const RingStack& stack, size_t limit) {
  std::vector<RankedRing> ranked;
  for (int p = 0; p < kPartCount; ++p) {
    const PartRings& part = stack.parts[size_t(p)];
    for (int i = 0; i < int(part.rings.size()); ++i)
      ranked.push_back({{Part(p), i}, part.rings[size_t(i)].quality.badness(stack.rays)});
  }
  const size_t n = std::min(limit, ranked.size());
  std::partial_sort(ranked.begin(), ranked.begin() + long(n), ranked.end(),
                    [](const RankedRing& a, const RankedRing& b) { return a.badness > b.badness; });
  ranked.resize(n);
  return ranked;
}

const Ring& ringOf(const RingStack& stack, const render::RingRef& ref) {
  return stack.parts[size_t(ref.part)].rings.at(size_t(ref.index));
}

}  // namespace

ContoursTab::ContoursTab(QWidget* parent) : ViewTab(render::ViewKind::Contours, parent) {
  field_ = new QComboBox;
  field_->setObjectName("ringField");
  for (render::RingField f : {render::RingField::Badness, render::RingField::EmptyRays,
                              render::RingField::FilledRays, render::RingField::MultiHitRays,
                              render::RingField::RadiusOutliers, render::RingField::CentreJump})
    field_->addItem(QString(render::ringFieldName(f)).replace('_', ' '), int(f));
  controls()->addWidget(new QLabel(tr("Colour rings by")));
  controls()->addWidget(field_);
  controls()->addWidget(new QLabel(tr("Click a ring to plot it.")));
  controls()->addStretch(1);

  plot_ = new RingPlot;
  worst_ = new QTableWidget(0, 6);
  worst_->setObjectName("worstRings");
  worst_->setHorizontalHeaderLabels(
      {tr("part"), tr("ring"), tr("level mm"), tr("badness"), tr("empty"), tr("multi-hit")});
  worst_->verticalHeader()->hide();
  worst_->setSelectionBehavior(QAbstractItemView::SelectRows);
  worst_->setSelectionMode(QAbstractItemView::SingleSelection);
  worst_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  worst_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  sidePanel()->addWidget(plot_, 3);
  sidePanel()->addWidget(new QLabel(tr("Worst rings")));
  sidePanel()->addWidget(worst_, 2);

  connect(field_, &QComboBox::currentIndexChanged, this, &ContoursTab::refresh);
  connect(view(), &VtkView::clicked, this, [this](QPoint position) {
    if (auto ring = ringAt(position)) selectRing(*ring);
  });
  connect(worst_, &QTableWidget::itemSelectionChanged, this, [this] {
    const auto rows = worst_->selectionModel()->selectedRows();
    if (rows.isEmpty()) return;
    QTableWidgetItem* item = worst_->item(rows.first().row(), 0);
    const render::RingRef ref{Part(item->data(Qt::UserRole).toInt()),
                              item->data(Qt::UserRole + 1).toInt()};
    if (!selected_ || selected_->part != ref.part || selected_->index != ref.index)
      selectRing(ref);
  });
}

bool ContoursTab::hasContent() const { return scan() && scan()->state.rings.has_value(); }

QString ContoursTab::missingContentText() const {
  return tr("Run the pipeline up to 'resample' to see the rings.");
}

void ContoursTab::scanChanged() {
  selected_.reset();
  plot_->clearRing();
  fillWorstRings();
}

void ContoursTab::fillWorstRings() {
  const QSignalBlocker block(worst_);
  worst_->setRowCount(0);
  if (!hasContent()) return;
  const RingStack& stack = *scan()->state.rings;
  const std::vector<RankedRing> ranked = rankRings(stack, kWorstRingRows);
  worst_->setRowCount(int(ranked.size()));
  for (int row = 0; row < int(ranked.size()); ++row) {
    const RankedRing& r = ranked[size_t(row)];
    const Ring& ring = ringOf(stack, r.ref);
    auto* partItem = new QTableWidgetItem(partName(r.ref.part));
    partItem->setData(Qt::UserRole, int(r.ref.part));
    partItem->setData(Qt::UserRole + 1, r.ref.index);
    worst_->setItem(row, 0, partItem);
    worst_->setItem(row, 1, new QTableWidgetItem(QString::number(r.ref.index)));
    worst_->setItem(row, 2, new QTableWidgetItem(QString::number(ring.level, 'f', 0)));
    worst_->setItem(row, 3, new QTableWidgetItem(QString::number(r.badness, 'f', 3)));
    worst_->setItem(row, 4, new QTableWidgetItem(QString::number(ring.quality.emptyRays)));
    worst_->setItem(row, 5, new QTableWidgetItem(QString::number(ring.quality.multiHitRays)));
  }
}

void ContoursTab::buildScene(vtkRenderer* renderer) const {
  const BodyState& state = scan()->state;
  render::ContoursViewInput input;
  input.rings = &*state.rings;
  if (state.contours && !state.bodyPoints.empty()) {
    input.contours = &*state.contours;
    input.bodyPoints = &state.bodyPoints;
  }
  render::ContoursViewOptions options;
  options.field = render::RingField(field_->currentData().toInt());
  options.highlight = selected_;
  render::addContoursView(renderer, input, options);
}

void ContoursTab::selectRing(const render::RingRef& ref) {
  if (!hasContent()) return;
  const RingStack& stack = *scan()->state.rings;
  const PartRings& part = stack.parts[size_t(ref.part)];
  if (ref.index < 0 || ref.index >= int(part.rings.size())) return;
  selected_ = ref;
  const Ring& ring = part.rings[size_t(ref.index)];
  plot_->setRing(ring, part.axis,
                 tr("%1 ring %2 at %3 mm: %4 empty rays")
                     .arg(partName(ref.part))
                     .arg(ref.index)
                     .arg(ring.level, 0, 'f', 0)
                     .arg(ring.quality.emptyRays));
  {
    const QSignalBlocker block(worst_);
    worst_->clearSelection();
    for (int row = 0; row < worst_->rowCount(); ++row) {
      QTableWidgetItem* item = worst_->item(row, 0);
      if (item->data(Qt::UserRole).toInt() == int(ref.part) &&
          item->data(Qt::UserRole + 1).toInt() == ref.index)
        worst_->selectRow(row);
    }
  }
  refresh();
}

std::optional<render::RingRef> ContoursTab::ringAt(QPoint position) const {
  if (!hasContent()) return std::nullopt;
  vtkRenderer* renderer = view()->renderer();
  const double dpr = view()->devicePixelRatioF();
  const int heightPx = renderer->GetRenderWindow()->GetSize()[1];
  const double x = position.x() * dpr, y = heightPx - 1 - position.y() * dpr;
  const RingStack& stack = *scan()->state.rings;
  std::optional<render::RingRef> best;
  double bestScore = 1e300;
  for (int p = 0; p < kPartCount; ++p) {
    const PartRings& part = stack.parts[size_t(p)];
    for (int i = 0; i < int(part.rings.size()); ++i)
      for (const Vec3& s : part.rings[size_t(i)].samples) {
        renderer->SetWorldPoint(s.x(), s.y(), s.z(), 1.0);
        renderer->WorldToDisplay();
        double d[3];
        renderer->GetDisplayPoint(d);
        const double pixels = std::hypot(d[0] - x, d[1] - y);
        if (pixels > kPickRadiusPx * dpr) continue;
        const double score = pixels + 200.0 * d[2];  // prefer the nearer side
        if (score < bestScore) bestScore = score, best = render::RingRef{Part(p), i};
      }
  }
  return best;
}

}  // namespace sf::studio
