#include "StudioOptions.h"

#include "render/ViewKind.h"
#include <QDir>
#include <QFileInfo>

namespace sf::studio {
namespace {

// "--name=value" or "--name value"; advances i when the value is the next argument.
bool takeValue(const QStringList& args, int& i, const QString& name, QString& value,
               QString& error) {
  const QString& arg = args[i];
  if (arg.startsWith(name + "=")) {
    value = arg.mid(name.size() + 1);
    return true;
  }
  if (arg != name) return false;
  if (i + 1 >= args.size() || args[i + 1].startsWith("--")) {
    error = name + " needs a value";
    return true;
  }
  value = args[++i];
  return true;
}

// An output folder of `shapefactor demo` (or any folder laid out alike): its
// scans/ (else the scans in it), its model.ply unless --model names one, and
// run the pipeline, so the Studio shows every view without further steps.
void openFolder(const QString& folder, StudioOptions& o) {
  const QDir dir(folder);
  const QDir scans(dir.filePath("scans"));
  const QStringList patterns = {"*.ply", "*.obj", "*.stl", "*.xyz", "*.csv", "*.txt", "*.pcd"};
  const QDir& from = scans.exists() ? scans : dir;
  for (const QString& name : from.entryList(patterns, QDir::Files, QDir::Name))
    if (name != "model.ply") o.files.append(from.filePath(name));
  if (o.model.isEmpty() && QFileInfo::exists(dir.filePath("model.ply"))) o.model = dir.filePath("model.ply");
  o.run = true;
}

}  // namespace

StudioOptions StudioOptions::parse(const QStringList& args) {
  StudioOptions o;
  QString size;
  QStringList folders;
  for (int i = 1; i < args.size() && o.error.isEmpty(); ++i) {
    const QString& arg = args[i];
    if (arg == "--run") o.run = true;
    else if (arg == "--quit") o.quit = true;
    else if (arg == "--help" || arg == "-h") o.help = true;
    else if (takeValue(args, i, "--project", o.project, o.error)) {}
    else if (takeValue(args, i, "--view", o.view, o.error)) {}
    else if (takeValue(args, i, "--model", o.model, o.error)) {}
    else if (takeValue(args, i, "--size-chart", o.sizeChart, o.error)) {}
    else if (takeValue(args, i, "--camera", o.camera, o.error)) {}
    else if (takeValue(args, i, "--screenshot", o.screenshot, o.error)) {}
    else if (takeValue(args, i, "--figure", o.figure, o.error)) {}
    else if (takeValue(args, i, "--window", size, o.error)) {}
    else if (arg.startsWith("--")) o.error = "unknown option " + arg;
    else if (QFileInfo(arg).isDir()) folders.append(arg);
    else o.files.append(arg);
  }
  if (!o.error.isEmpty()) return o;
  for (const QString& folder : folders) openFolder(folder, o);
  if (!o.view.isEmpty() && !render::parseViewKind(o.view.toStdString()))
    o.error = "--view must be cloud, contours, heatmap or morph, not '" + o.view + "'";
  else if (!o.camera.isEmpty() && !render::parseCameraPreset(o.camera.toStdString()))
    o.error = "--camera must be front, side, back or iso, not '" + o.camera + "'";
  if (o.error.isEmpty() && !o.sizeChart.isEmpty() && o.model.isEmpty())
    o.error = "--size-chart needs --model (the model the chart is graded with)";
  if (!size.isEmpty()) {
    const QStringList wh = size.split('x');
    bool okW = false, okH = false;
    if (wh.size() == 2) o.windowSize = QSize(wh[0].toInt(&okW), wh[1].toInt(&okH));
    if (!okW || !okH || o.windowSize.width() < 200 || o.windowSize.height() < 200)
      o.error = "--window must be WIDTHxHEIGHT (at least 200x200), not '" + size + "'";
  }
  return o;
}

QString StudioOptions::usage() {
  return "usage: shapefactor-studio [FILES...] [--project P] [--model M] [--size-chart CSV] [--run]\n"
         "                          [--view NAME]"
         " [--camera front|side|back|iso] [--window WxH]\n"
         "                          [--screenshot PNG] [--figure PNG] [--quit]\n"
         "  FILES         scans to open (PLY, OBJ, STL, XYZ/CSV/TXT, PCD), or a folder such\n"
         "                as demo-output/ (its scans/, its model.ply, and --run)\n"
         "  --project P   open a studio project (.sfproj JSON) first\n"
         "  --model M     open a shape-factor model (heatmap and morph views)\n"
         "  --size-chart CSV  grade a size chart with the model in the size-run tab\n"
         "                (with --camera side: the line-up from the side)\n"
         "  --run         run every step on every scan\n"
         "  --view NAME   show the cloud, contours, heatmap or morph view\n"
         "  --screenshot  save the main window as PNG\n"
         "  --figure      export the shown view as an 800x1200 PNG figure; with\n"
         "                --size-chart the line-up (1600x800) and contour (1500x600)\n"
         "                figures as PNG_lineup.png and PNG_contours.png\n"
         "  --quit        exit afterwards (exit code 1 if a scan failed)\n";
}

}  // namespace sf::studio
