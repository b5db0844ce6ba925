#include "LogView.h"

namespace sf::studio {

LogView::LogView(QWidget* parent) : QPlainTextEdit(parent) {
  setObjectName("log");
  setReadOnly(true);
  setMaximumBlockCount(5000);
}

void LogView::addLine(const QString& line) {
  if (held_) waiting_.append(line);
  else appendPlainText(line);
}

void LogView::setHeld(bool held) {
  held_ = held;
  if (held_ || waiting_.isEmpty()) return;
  appendPlainText(waiting_.join('\n'));
  waiting_.clear();
}

QString LogView::allText() const {
  const QString shown = toPlainText();
  if (waiting_.isEmpty()) return shown;
  return shown.isEmpty() ? waiting_.join('\n') : shown + '\n' + waiting_.join('\n');
}

}  // namespace sf::studio
