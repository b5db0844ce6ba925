#include "LandmarksPlugin.h"
#include "core/Error.h"
#include "landmarks/LandmarkDetector.h"
#include "pipeline/OptionBindings.h"
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace sf::plugins {
namespace {

// A manual landmark file: {"left_armpit":[x,y,z], "right_armpit":[..], "crotch":[..]}
// in the scan's own frame in mm (the keys and frame of the report), either at
// the top level or under "landmarks".
Landmark readManual(const QJsonObject& obj, const char* key, const std::string& file,
                    const BodyFrame& frame) {
  const QJsonArray a = obj.value(key).toArray();
  if (a.size() != 3 || !a[0].isDouble() || !a[1].isDouble() || !a[2].isDouble())
    throwBadInput(file, std::string("\"") + key + "\" must be an array of 3 numbers (scan frame, mm)");
  Landmark l;
  l.position = frame.toBody(Vec3(float(a[0].toDouble()), float(a[1].toDouble()), float(a[2].toDouble())));
  l.confidence = 1.0;
  l.manual = true;
  return l;
}

Landmarks readLandmarkFile(const std::string& file, const BodyState& s, double neckShare) {
  QFile f(QString::fromStdString(file));
  if (!f.open(QIODevice::ReadOnly)) throwBadInput(file, "cannot open the landmarks file");
  QJsonParseError err;
  const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &err);
  if (doc.isNull() || !doc.isObject())
    throwBadInput(file, "not a JSON object: " + err.errorString().toStdString());
  QJsonObject obj = doc.object();
  if (obj.contains("landmarks")) obj = obj.value("landmarks").toObject();
  Landmarks lm;
  lm.leftArmpit = readManual(obj, "left_armpit", file, *s.frame);
  lm.rightArmpit = readManual(obj, "right_armpit", file, *s.frame);
  lm.crotch = readManual(obj, "crotch", file, *s.frame);
  lm.neck = neckLandmark(s.bodyPoints, lm, s.frame->stature, neckShare);
  lm.valid = true;
  return lm;
}

// The detector's options and a file of landmarks placed by hand instead.
struct LandmarkStepOptions {
  LandmarkOptions detect;
  std::string landmarksFile;
};

const OptionBindings<LandmarkStepOptions>& bindings() {
  using O = LandmarkStepOptions;
  static const auto all = OptionBindings<O>()
      .number("pixel_mm", [](O& o) -> double& { return o.detect.pixelMm; }, 0.5, 10, "mm",
              "Raster resolution of the frontal projection")
      .number("close_kernel_px", [](O& o) -> int& { return o.detect.closeKernelPx; }, 1, 31, "px",
              "Morphological closing that fills the gaps between samples")
      .number("min_gap_depth_mm", [](O& o) -> double& { return o.detect.minGapDepthMm; }, 5, 500, "mm",
              "Silhouette concavities shallower than this are not gaps")
      .number("neck_share", [](O& o) -> double& { return o.detect.neckShare; }, 0.1, 0.9, "",
              "Neck level as a share of the armpit-to-vertex distance")
      .text("landmarks_file", &O::landmarksFile,
            "JSON file with left_armpit, right_armpit, crotch (scan frame, mm); skips detection");
  return all;
}

class LandmarksStep : public Step {
public:
  StepInfo info() const override {
    return {"landmarks.silhouette", "landmarks", "Silhouette gap apexes (OpenCV)",
            "Armpits and crotch as apexes of the gaps in the frontal silhouette, refined on "
            "the points; or read from a JSON file."};
  }
  ParameterSchema parameters() const override { return bindings().schema(); }

protected:
  void checkInputs(const BodyState& s) const override {
    if (!s.frame) throwBadUsage("landmarks need the body frame (run align first)");
  }
  void execute(BodyState& s, const ParameterSet& p) const override {
    const LandmarkStepOptions o = bindings().options(p);
    s.landmarks = o.landmarksFile.empty() ? detectLandmarks(s.bodyPoints, s.frame->stature, o.detect)
                                          : readLandmarkFile(o.landmarksFile, s, o.detect.neckShare);
    for (const Landmark* l : {&s.landmarks->crotch, &s.landmarks->leftArmpit, &s.landmarks->rightArmpit})
      if (!l->warning.empty()) s.warnings.push_back(l->warning);
  }
};

}  // namespace

std::vector<std::shared_ptr<const Step>> LandmarksPlugin::steps() const {
  return {std::make_shared<LandmarksStep>()};
}

}  // namespace sf::plugins
