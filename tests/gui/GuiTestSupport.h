#pragma once
// Shared pieces of the GUI tests: one QApplication for the whole program
// (created on first use, xcb platform, VTK's surface format) and image checks.
#include <QColor>
#include <QImage>
#include <QRectF>
#include <QString>
#include <memory>
#include <vector>

class QWidget;
class vtkRenderer;

namespace sf {
struct BodyState;
namespace shapefactor { class Model; }
}  // namespace sf

namespace sf::studio::test {

// Creates the application on first call. Needs an X display (xvfb-run).
void ensureApplication();
// Shows `widget` and waits until it is exposed and has painted.
bool showAndWait(QWidget* widget);
// Share of pixels differing from `background` by more than `tolerance` in any channel.
double foregroundShare(const QImage& image, QColor background = Qt::white, int tolerance = 12);
// Bounding box of the pixels differing from `background` (empty if none).
QRectF foregroundBox(const QImage& image, QColor background = Qt::white, int tolerance = 12);
// Vertex counts of the renderer's visible point actors (vertex cells only),
// in actor order: what a view draws of a cloud.
std::vector<long long> drawnPointCounts(vtkRenderer* renderer);
// Where test images are written for a human to look at.
QString outputPath(const QString& fileName);
// The phantom or a population scan, whichever exists ("" if none).
QString sampleScanPath();
// A one-size (bust) model made from a processed scan: the factor moves every
// torso vertex horizontally outwards from the torso's centre by 1/(2 pi) mm
// per mm, so a morph's bust grows about 1:1 with the request. R^2 is 0.5
// everywhere; `members` is the population size it claims.
std::shared_ptr<const shapefactor::Model> radialBustModel(const BodyState& state, double bust, int members);

}  // namespace sf::studio::test
