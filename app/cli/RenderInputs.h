#pragma once
// What `shapefactor render` draws: the request read from the command line and
// the data loaded for it (a scan run through the pipeline, or a body mesh).
#include "render/CloudView.h"
#include "render/ContoursView.h"
#include "render/FigureExport.h"
#include "pipeline/BodyState.h"
#include <optional>
#include <string>
#include <vector>

namespace sf::cli {

class CommandContext;

struct RenderRequest {
  std::string file;
  render::ViewKind view = render::ViewKind::Cloud;
  std::string png;
  render::FigureOptions figure;
  render::CloudColoring colourBy = render::CloudColoring::Part;
  std::string field;        // heatmap: a per-vertex property, "height", or with sizeName
                            // a model field: factor, factor_normal, r2
  std::string sizeName;     // heatmap of a model file: the size (e.g. bust)
  std::string reportPath;   // body mesh: report with scan_to_body (default: sibling)
  std::optional<render::RingRef> highlight;
  bool showRemoved = false;  // cloud: the clean step's removed points in grey
  bool showLandmarkNames = true;  // cloud: each landmark's caption
  int benchFrames = 0;      // > 0: print frames per second instead of only writing the PNG
};

// The loaded data; builder() adds the requested view to a renderer (fresh
// actors on every call, so it can feed several windows).
class RenderScene {
public:
  RenderScene(RenderRequest request, CommandContext& context);
  render::SceneBuilder builder() const;
  const RenderRequest& request() const { return request_; }

private:
  void loadScan(CommandContext& context);
  void loadBodyMesh();
  void chooseHeatmapField();
  void addView(vtkRenderer* renderer) const;

  RenderRequest request_;
  BodyState state_;                    // scans: the pipeline's result
  std::vector<Vec3> meshVertices_;     // body frame
  std::vector<Triangle> meshFaces_;
  std::map<std::string, std::vector<float>> meshFields_;
  std::vector<float> heatmapValues_, distances_;
  std::string heatmapUnit_;
};

}  // namespace sf::cli
