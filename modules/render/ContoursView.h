#pragma once
// The resampled rings as closed polylines coloured by their quality, with the
// slab points faint behind them and one ring optionally highlighted.
#include "core/ContourStack.h"
#include "core/RingStack.h"
#include <optional>
#include <vector>

class vtkActor;
class vtkRenderer;

namespace sf::render {

enum class RingField { Badness, EmptyRays, FilledRays, MultiHitRays, RadiusOutliers, CentreJump };
const char* ringFieldName(RingField field);  // "badness", "empty_rays", ...
double ringFieldValue(const RingQuality& quality, RingField field, int rays);

struct RingRef {
  Part part = Part::Torso;
  int index = 0;  // into PartRings::rings
};

struct ContoursViewInput {
  const RingStack* rings = nullptr;              // required
  const ContourStack* contours = nullptr;        // optional, with bodyPoints: slab points
  const std::vector<Vec3>* bodyPoints = nullptr;
};

struct ContoursViewOptions {
  RingField field = RingField::Badness;
  std::optional<std::array<double, 2>> range;  // auto (over all rings) if unset
  float lineWidth = 2.f;
  bool showSlabPoints = true;
  double slabPointOpacity = 0.15;
  std::optional<RingRef> highlight;            // drawn thick, in magenta
  bool showScalarBar = true;
};

// Adds fresh actors; returns the ring actor. Throws BadUsage without rings or
// for a highlight naming a missing ring.
vtkActor* addContoursView(vtkRenderer* renderer, const ContoursViewInput& input,
                          const ContoursViewOptions& options = {});

}  // namespace sf::render
