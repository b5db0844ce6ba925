#include "FigureDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

namespace sf::studio {

FigureDialog::FigureDialog(const QString& suggestedPath, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Export figure"));
  auto* form = form_ = new QFormLayout(this);
  width_ = new QSpinBox;
  height_ = new QSpinBox;
  for (QSpinBox* spin : {width_, height_}) {
    spin->setRange(16, 16384);
    spin->setSuffix(" px");
  }
  width_->setValue(800);
  height_->setValue(1200);
  scale_ = new QComboBox;
  scale_->addItem("1x", 1);
  scale_->addItem("2x", 2);
  scale_->addItem("4x", 4);
  scale_->setToolTip(tr("The PNG is size x scale pixels; text, points and lines grow with it"));
  transparent_ = new QCheckBox(tr("Transparent background"));
  scope_ = new QComboBox;
  scope_->addItem(tr("Current view"));
  scope_->addItem(tr("All views (one PNG each, _<view> added to the name)"));
  path_ = new QLineEdit(suggestedPath);
  auto* browse = new QPushButton(tr("…"));
  auto* pathRow = new QHBoxLayout;
  pathRow->addWidget(path_);
  pathRow->addWidget(browse);
  form->addRow(tr("Width"), width_);
  form->addRow(tr("Height"), height_);
  form->addRow(tr("Scale"), scale_);
  form->addRow(transparent_);
  form->addRow(tr("Views"), scope_);
  form->addRow(tr("File"), pathRow);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString file =
        QFileDialog::getSaveFileName(this, tr("Figure file"), path_->text(), tr("PNG (*.png)"));
    if (!file.isEmpty()) path_->setText(file);
  });
}

void FigureDialog::setSingleFigure(QSize defaultSize) {
  width_->setValue(defaultSize.width());
  height_->setValue(defaultSize.height());
  scope_->setCurrentIndex(0);
  form_->setRowVisible(scope_, false);
}

FigureSettings FigureDialog::settings() const {
  FigureSettings s;
  s.width = width_->value();
  s.height = height_->value();
  s.scale = scale_->currentData().toInt();
  s.transparent = transparent_->isChecked();
  s.allViews = scope_->currentIndex() == 1;
  return s;
}

QString FigureDialog::path() const { return path_->text(); }

}  // namespace sf::studio
