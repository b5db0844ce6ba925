#pragma once
// Shared pieces of the GUI tests: one QApplication for the whole program
// (created on first use, xcb platform, VTK's surface format) and image checks.
#include <QColor>
#include <QImage>
#include <QRectF>
#include <QString>

class QWidget;

namespace sf::studio::test {

// Creates the application on first call. Needs an X display (xvfb-run).
void ensureApplication();
// Shows `widget` and waits until it is exposed and has painted.
bool showAndWait(QWidget* widget);
// Share of pixels differing from `background` by more than `tolerance` in any channel.
double foregroundShare(const QImage& image, QColor background = Qt::white, int tolerance = 12);
// Bounding box of the pixels differing from `background` (empty if none).
QRectF foregroundBox(const QImage& image, QColor background = Qt::white, int tolerance = 12);
// Where test images are written for a human to look at.
QString outputPath(const QString& fileName);
// The phantom or a population scan, whichever exists ("" if none).
QString sampleScanPath();

}  // namespace sf::studio::test
