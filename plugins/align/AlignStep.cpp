#include "AlignPlugin.h"
#include "align/Align.h"
#include "core/Error.h"
#include "pipeline/OptionBindings.h"
#include <optional>
#include <string>

namespace sf::plugins {
namespace {

// Which scan axis the body's up is, when it is not the scan's +Z: what was
// assumed for a lying, upside-down or Y-up scan, for the user to check.
std::optional<std::string> upAxisNote(const BodyFrame& frame) {
  const Eigen::Vector3d up = frame.scanToBody.topLeftCorner<3, 3>().row(2).transpose();  // in scan axes
  Eigen::Index axis = 0;
  up.cwiseAbs().maxCoeff(&axis);
  if (axis == 2 && up.z() > 0) return std::nullopt;
  const char* names[] = {"X", "Y", "Z"};
  return std::string("assumed up = the scan's ") + (up(axis) > 0 ? "+" : "-") + names[axis] +
         " axis (the body's longest extent, head told from feet by shape)";
}

const OptionBindings<AlignOptions>& bindings() {
  static const auto all = OptionBindings<AlignOptions>()
      .number("snap_to_axis_deg", &AlignOptions::snapToAxisDeg, 0, 45, "deg",
              "Take a scanner axis as exactly vertical when PCA's up is this close to it")
      .number("floor_points", &AlignOptions::floorPoints, 1, 10000, "points",
              "The floor is the mean height of this many lowest points")
      .number("head_cap_mm", &AlignOptions::headCapMm, 5, 200, "mm",
              "Top band fitted to restore the crown the scanner missed");
  return all;
}

class AlignStep : public Step {
public:
  StepInfo info() const override {
    return {"align.pca", "align", "PCA body frame",
            "Up = the floor's normal when clean found a floor, else the largest spread (head up); "
            "depth = smallest spread (toes forward); floor at z = 0."};
  }
  ParameterSchema parameters() const override { return bindings().schema(); }

protected:
  void checkInputs(const BodyState& s) const override {
    if (s.scan.empty()) throwBadUsage("align needs a loaded scan");
  }
  void execute(BodyState& s, const ParameterSet& p) const override {
    AlignOptions o = bindings().options(p);
    if (s.cleaning) o.floor = s.cleaning->floor;
    BodyFrame frame = alignBody(s.scan.points, o);
    frame.unitScale = millimetresPer(s.scan.sourceUnits);
    s.bodyPoints = toBodyFrame(frame, s.scan.points);
    s.frame = frame;
    if (auto note = upAxisNote(frame)) s.warnings.push_back(*note);
  }
};

}  // namespace

std::vector<std::shared_ptr<const Step>> AlignPlugin::steps() const {
  return {std::make_shared<AlignStep>()};
}

}  // namespace sf::plugins
