#pragma once
// How well the body mesh follows the scan, per mesh vertex: the mean distance
// from the scan points nearest to that vertex to the mesh surface (mm). Shown
// as the heatmap when no shape-factor model is loaded.
#include "pipeline/BodyState.h"
#include <vector>

namespace sf::studio {

// Empty if the state has no mesh or no body-frame points. Uses every
// `stride`-th point (the field is smooth; all 150k points are not needed).
std::vector<float> vertexFitError(const BodyState& state, int stride = 4);

}  // namespace sf::studio
