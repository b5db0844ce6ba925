#pragma once
// Asks for the figure size, scale, transparency, scope and file.
#include "FigureSettings.h"
#include <QDialog>

class QCheckBox;
class QComboBox;
class QFormLayout;
class QLineEdit;
class QSpinBox;

namespace sf::studio {

class FigureDialog : public QDialog {
  Q_OBJECT
public:
  explicit FigureDialog(const QString& suggestedPath, QWidget* parent = nullptr);
  // One figure of a given default size (the size-run figures): no "all views" choice.
  void setSingleFigure(QSize defaultSize);
  FigureSettings settings() const;
  QString path() const;

private:
  QSpinBox *width_, *height_;
  QComboBox* scale_;
  QCheckBox* transparent_;
  QComboBox* scope_;
  QLineEdit* path_;
  QFormLayout* form_;
};

}  // namespace sf::studio
