#include "MeshPlugin.h"
#include "core/Error.h"
#include "mesh/BuildMesh.h"
#include "pipeline/OptionBindings.h"

namespace sf::plugins {
namespace {

const char* kRingParams[kPartCount] = {"rings_head", "rings_torso", "rings_left_arm",
                                       "rings_right_arm", "rings_left_leg", "rings_right_leg"};

OptionBindings<MeshOptions> makeBindings() {
  OptionBindings<MeshOptions> all;
  for (size_t p = 0; p < size_t(kPartCount); ++p)
    all.number(kRingParams[p], [p](MeshOptions& o) -> int& { return o.ringsPerPart[p]; }, 2, 5000, "rings",
               std::string("Rings of the ") + kPartNames[p] + " (the same on every body of a population)");
  all.choice("ends", &MeshOptions::ends, {{"landmarks", PartEnds::Landmarks}, {"data", PartEnds::DataExtent}},
             "Part ends: landmark levels (crotch, armpits, neck) or the extent of the data");
  return all;
}

const OptionBindings<MeshOptions>& bindings() {
  static const OptionBindings<MeshOptions> all = makeBindings();
  return all;
}

class MeshStep : public Step {
public:
  StepInfo info() const override {
    return {"mesh.rings", "mesh", "Consistent-topology rings",
            "Fixed rings per part at normalised heights, triangle strips and end caps: the same "
            "topology for every body."};
  }
  ParameterSchema parameters() const override { return bindings().schema(); }

protected:
  void checkInputs(const BodyState& s) const override {
    if (!s.rings || !s.landmarks) throwBadUsage("mesh needs rings (run resample first)");
  }
  void execute(BodyState& s, const ParameterSet& p) const override {
    s.mesh = buildMesh(*s.rings, *s.landmarks, bindings().options(p));
  }
};

}  // namespace

std::vector<std::shared_ptr<const Step>> MeshPlugin::steps() const {
  return {std::make_shared<MeshStep>()};
}

}  // namespace sf::plugins
