#include "MeshPlugin.h"
#include "core/Error.h"
#include "mesh/BuildMesh.h"

namespace sf::plugins {
namespace {

const char* kRingParams[kPartCount] = {"rings_head", "rings_torso", "rings_left_arm",
                                       "rings_right_arm", "rings_left_leg", "rings_right_leg"};

class MeshStep : public Step {
public:
  StepInfo info() const override {
    return {"mesh.rings", "mesh", "Consistent-topology rings",
            "Fixed rings per part at normalised heights, triangle strips and end caps: the same "
            "topology for every body."};
  }
  ParameterSchema parameters() const override {
    const MeshOptions d;
    ParameterSchema schema;
    for (int p = 0; p < kPartCount; ++p)
      schema.push_back({kRingParams[p], ParameterType::Int, d.ringsPerPart[size_t(p)], 2, 5000,
                        "rings", std::string("Rings of the ") + kPartNames[size_t(p)] +
                                     " (the same on every body of a population)"});
    schema.push_back({"ends", ParameterType::Choice,
                      std::string(d.ends == PartEnds::Landmarks ? "landmarks" : "data"), 0, 0, "",
                      "Part ends: landmark levels (crotch, armpits, neck) or the extent of the data",
                      {"landmarks", "data"}});
    return schema;
  }

protected:
  void checkInputs(const BodyState& s) const override {
    if (!s.rings || !s.landmarks) throwBadUsage("mesh needs rings (run resample first)");
  }
  void execute(BodyState& s, const ParameterSet& p) const override {
    const auto schema = parameters();
    MeshOptions o;
    for (int i = 0; i < kPartCount; ++i) o.ringsPerPart[size_t(i)] = p.getInt(schema, kRingParams[i]);
    o.ends = p.getString(schema, "ends") == "landmarks" ? PartEnds::Landmarks : PartEnds::DataExtent;
    s.mesh = buildMesh(*s.rings, *s.landmarks, o);
  }
};

}  // namespace

std::vector<std::shared_ptr<const Step>> MeshPlugin::steps() const {
  return {std::make_shared<MeshStep>()};
}

}  // namespace sf::plugins
