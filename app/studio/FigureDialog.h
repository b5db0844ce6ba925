#pragma once
// Asks for the figure size, scale, transparency, scope and file.
#include "FigureSettings.h"
#include <QDialog>

class QCheckBox;
class QComboBox;
class QLineEdit;
class QSpinBox;

namespace sf::studio {

class FigureDialog : public QDialog {
  Q_OBJECT
public:
  explicit FigureDialog(const QString& suggestedPath, QWidget* parent = nullptr);
  FigureSettings settings() const;
  QString path() const;

private:
  QSpinBox *width_, *height_;
  QComboBox* scale_;
  QCheckBox* transparent_;
  QComboBox* scope_;
  QLineEdit* path_;
};

}  // namespace sf::studio
