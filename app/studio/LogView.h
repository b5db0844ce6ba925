#pragma once
// The log dock's text. Lines may be held back for a moment and shown together
// (a short rerun's lines with its result): under llvmpipe every repaint
// composes the whole window, so a line shown mid-run slows the run it reports.
#include <QPlainTextEdit>
#include <QStringList>

namespace sf::studio {

class LogView : public QPlainTextEdit {
  Q_OBJECT
public:
  explicit LogView(QWidget* parent = nullptr);

  void addLine(const QString& line);
  // While held, lines wait; releasing shows them in one update.
  void setHeld(bool held);
  // What the log holds, shown or waiting.
  QString allText() const;

private:
  bool held_ = false;
  QStringList waiting_;
};

}  // namespace sf::studio
