#include "render/CloudView.h"

#include "core/Error.h"
#include "render/ColorMap.h"
#include "render/PointSplatMapper.h"
#include "render/VtkData.h"

#include <vtkActor.h>
#include <vtkCaptionActor2D.h>
#include <vtkDataSet.h>
#include <vtkMapper.h>
#include <vtkProperty2D.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>
#include <limits>
#include <string>
#include <utility>

namespace sf::render {
namespace {

vtkSmartPointer<vtkUnsignedCharArray> partColorArray(const std::vector<uint8_t>& parts) {
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetName("part_color");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(vtkIdType(parts.size()));
  unsigned char* out = colors->GetPointer(0);
  std::array<std::array<unsigned char, 3>, 256> byPart{};
  for (auto& c : byPart) c = {128, 128, 128};  // unknown labels: grey
  for (int p = 0; p < kPartCount; ++p)
    for (int k = 0; k < 3; ++k) byPart[p][k] = static_cast<unsigned char>(partColors()[p][k] * 255.0 + 0.5);
  for (size_t i = 0; i < parts.size(); ++i)
    for (int k = 0; k < 3; ++k) out[3 * i + k] = byPart[parts[i]][k];
  return colors;
}

std::vector<float> heights(const std::vector<Vec3>& points) {
  std::vector<float> z(points.size());
  for (size_t i = 0; i < points.size(); ++i) z[i] = points[i].z();
  return z;
}

void requireSameCount(const void* data, size_t count, size_t points, const char* what) {
  if (!data) throwBadUsage(std::string("render: colouring by ") + what + " needs per-point " + what);
  if (count != points)
    throwBadUsage(std::string("render: ") + std::to_string(count) + " " + what + " values for " +
                  std::to_string(points) + " points");
}

// 0 .. 98th percentile: a few far outliers (stray scan points) would
// otherwise squeeze every other point into the map's darkest colour.
std::array<double, 2> robustDistanceRange(const std::vector<float>& values) {
  std::vector<float> finite;
  finite.reserve(values.size());
  for (float v : values)
    if (std::isfinite(v)) finite.push_back(v);
  if (finite.empty()) return {0.0, 1.0};
  const size_t k = size_t(0.98 * double(finite.size() - 1));
  std::nth_element(finite.begin(), finite.begin() + long(k), finite.end());
  return {0.0, std::max(double(finite[k]), 1e-3)};
}

// Colours the cloud's points by a scalar through a viridis table; adds the bar.
void colorByScalar(vtkRenderer* renderer, vtkPolyData* poly, vtkPolyDataMapper* mapper,
                   const std::vector<float>& values, const char* title,
                   std::array<double, 2> range, bool scalarBar) {
  poly->GetPointData()->SetScalars(toFloatArray(values, title));
  vtkSmartPointer<vtkLookupTable> table;
  table.TakeReference(newLookupTable(ColorMapKind::Viridis, range[0], range[1]));
  mapper->SetLookupTable(table);
  mapper->SetScalarRange(range[0], range[1]);
  mapper->SetScalarModeToUsePointData();
  mapper->ScalarVisibilityOn();
  if (scalarBar) addScalarBar(renderer, table, title);
}

// "left armpit" for "left_armpit".
std::string landmarkCaption(size_t index) {
  std::string caption = Landmarks::kNames[index];
  std::replace(caption.begin(), caption.end(), '_', ' ');
  return caption;
}

// Landmark i of Landmarks::kNames: the landmark step's in magenta (orange when
// doubtful), those the measure step found on the mesh in blue and smaller, so
// a user tells the detector's from the measurements' at a glance.
void addLandmark(vtkRenderer* renderer, const Landmark& landmark, size_t index,
                 const CloudViewOptions& options) {
  const bool measured = index >= Landmarks::kDetectedCount;
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->SetCenter(landmark.position.x(), landmark.position.y(), landmark.position.z());
  sphere->SetRadius(options.landmarkRadiusMm * (measured ? 0.7 : 1.0));
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(sphere->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  // Low confidence shows orange instead of magenta, so doubtful detections stand out.
  if (measured) actor->GetProperty()->SetColor(0.1, 0.45, 0.95);
  else if (landmark.confidence < 0.5) actor->GetProperty()->SetColor(1.0, 0.55, 0.0);
  else actor->GetProperty()->SetColor(0.9, 0.1, 0.8);
  renderer->AddActor(actor);
  if (!options.showLandmarkNames) return;
  // A 2D caption with a leader to the landmark: drawn over the points, so the
  // name and the exact place stay visible even where the sphere is hidden
  // (armpits and crotch are inside the cloud's silhouette).
  auto caption = vtkSmartPointer<vtkCaptionActor2D>::New();
  caption->SetCaption(landmarkCaption(index).c_str());
  caption->SetAttachmentPoint(landmark.position.x(), landmark.position.y(), landmark.position.z());
  caption->BorderOff();
  caption->LeaderOn();
  caption->ThreeDimensionalLeaderOff();
  caption->GetProperty()->SetColor(0.1, 0.1, 0.1);
  caption->GetProperty()->SetLineWidth(1);
  // Pixels from the point; the cervicale's sits above the neck's, which it
  // is next to in a front view.
  const bool cervicale = std::string(Landmarks::kNames[index]) == "cervicale";
  caption->SetPosition(options.landmarkRadiusMm > 0 ? 18 : 12, cervicale ? 42 : 18);
  caption->SetPosition2(0.22, 0.035);  // box size, fraction of the viewport: scales with the figure
  vtkTextProperty* text = caption->GetCaptionTextProperty();
  text->SetColor(0.1, 0.1, 0.1);
  text->ShadowOff();
  text->BoldOff();
  text->ItalicOff();
  text->SetJustificationToLeft();
  text->SetBackgroundColor(1, 1, 1);  // readable over dark point colours
  text->SetBackgroundOpacity(0.6);
  renderer->AddActor2D(caption);
}

// Interleaves the low 10 bits of x with two zero bits after each.
uint32_t spreadBits(uint32_t x) {
  x &= 0x3ffu;
  x = (x | x << 16) & 0x030000ffu;
  x = (x | x << 8) & 0x0300f00fu;
  x = (x | x << 4) & 0x030c30c3u;
  x = (x | x << 2) & 0x09249249u;
  return x;
}

// Point indices in ascending key order, equal keys in index order (a stable
// LSD radix sort of 3 x 11 bits: about a tenth of std::sort's time on the
// dense scan, which the Studio rebuilds after every landmark drag).
std::vector<uint32_t> sortedByKey(const std::vector<uint32_t>& keys) {
  constexpr int kBits = 11;
  constexpr uint32_t kBuckets = 1u << kBits;
  std::vector<uint32_t> order(keys.size()), next(keys.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = uint32_t(i);
  for (int shift = 0; shift < 32; shift += kBits) {
    std::vector<uint32_t> start(kBuckets + 1, 0);
    for (uint32_t key : keys) ++start[((key >> shift) & (kBuckets - 1)) + 1];
    for (uint32_t b = 0; b < kBuckets; ++b) start[b + 1] += start[b];
    for (uint32_t i : order) next[start[(keys[i] >> shift) & (kBuckets - 1)]++] = i;
    order.swap(next);
  }
  return order;
}

// The points in Z order (Morton code of cells of at least 2 mm, 1024 a
// side). Drawn in this order, points that follow each other land next to
// each other on the screen: the splatter's depth buffer stays in the cache
// (and llvmpipe, with GL points, stays in one tile's memory; about half its
// time: docs/performance.md). The image is the same: the depth test decides.
std::vector<uint32_t> spatialOrder(const std::vector<Vec3>& points) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<float>::max());
  Vec3 hi = Vec3::Constant(std::numeric_limits<float>::lowest());
  for (const Vec3& p : points)
    if (p.allFinite()) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  constexpr float kMaxCell = 1023.f;
  const float cellMm = std::max(2.f, (hi - lo).maxCoeff() / kMaxCell);
  std::vector<uint32_t> keys(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    uint32_t key = ~uint32_t(0);  // non-finite points last
    if (points[i].allFinite()) {
      const Vec3 g = ((points[i] - lo) / cellMm).cwiseMin(kMaxCell);
      key = spreadBits(uint32_t(g.x())) | spreadBits(uint32_t(g.y())) << 1 | spreadBits(uint32_t(g.z())) << 2;
    }
    keys[i] = key;
  }
  return sortedByKey(keys);
}

template <class T>
std::vector<T> permuted(const std::vector<T>& values, const std::vector<uint32_t>& order) {
  std::vector<T> out(order.size());
  for (size_t k = 0; k < order.size(); ++k) out[k] = values[order[k]];
  return out;
}

// The cloud's points in Z order, as drawn, and their VTK points and vertices.
struct SortedCloud {
  std::vector<Vec3> source;  // the points as given
  std::vector<uint32_t> order;
  std::vector<Vec3> points;  // source in `order`
  vtkSmartPointer<vtkPolyData> shape;
};

// The Studio rebuilds the cloud view from scratch after every landmark drag
// (its rerun leaves the points as they were) and on each move of the drag's
// preview: the last cloud's order and VTK arrays are kept and reused while
// the points are the same (a compare of their bytes, a fraction of a
// millisecond, against several for the sort and copies).
std::shared_ptr<const SortedCloud> sortedCloud(const std::vector<Vec3>& points) {
  static std::mutex mutex;
  static std::shared_ptr<const SortedCloud> last;
  std::lock_guard<std::mutex> lock(mutex);
  if (last && last->source.size() == points.size() &&
      std::memcmp(last->source.data(), points.data(), points.size() * sizeof(Vec3)) == 0)
    return last;
  auto cloud = std::make_shared<SortedCloud>();
  cloud->source = points;
  cloud->order = spatialOrder(points);
  cloud->points = permuted(points, cloud->order);
  cloud->shape = newVertexPolyData(cloud->points);
  last = cloud;
  return last;
}

// Unlit points of one colour, like the cloud's (no normals).
void addRemovedPoints(vtkRenderer* renderer, const std::vector<Vec3>& removed, float pointSize) {
  auto mapper = vtkSmartPointer<PointSplatMapper>::New();
  mapper->SetInputData(newVertexPolyData(removed));
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(kRemovedGrey[0] / 255.0, kRemovedGrey[1] / 255.0, kRemovedGrey[2] / 255.0);
  actor->GetProperty()->SetPointSize(pointSize);
  actor->GetProperty()->SetLighting(false);
  renderer->AddActor(actor);
}

}  // namespace

std::vector<Vec3> removedPointsShown(const ScanCleaning& cleaning, const BodyFrame* frame) {
  if (!frame) return cleaning.removedPoints;
  std::vector<Vec3> out;
  out.reserve(cleaning.removedPoints.size());
  for (const Vec3& p : cleaning.removedPoints) out.push_back(frame->toBody(p));
  return out;
}

namespace {

// The cloud actor's colours from new part labels of the same points.
void setPartColours(vtkActor* actor, const CloudViewInput& input) {
  const std::shared_ptr<const SortedCloud> sorted = sortedCloud(*input.points);
  vtkDataSet* poly = actor->GetMapper()->GetInput();
  poly->GetPointData()->SetScalars(partColorArray(permuted(*input.parts, sorted->order)));
}

vtkActor* addPointActor(vtkRenderer* renderer, const CloudViewInput& input, const CloudViewOptions& options) {
  const std::shared_ptr<const SortedCloud> sorted = sortedCloud(*input.points);
  const std::vector<uint32_t>& order = sorted->order;
  const std::vector<Vec3>& points = sorted->points;
  auto poly = vtkSmartPointer<vtkPolyData>::New();  // its own scalars, shared points
  poly->SetPoints(sorted->shape->GetPoints());
  poly->SetVerts(sorted->shape->GetVerts());
  // Drawn by the CPU, not as GL points: 320k GL points cost llvmpipe 35-80 ms a frame.
  auto mapper = vtkSmartPointer<PointSplatMapper>::New();
  mapper->SetInputData(poly);
  switch (options.coloring) {
    case CloudColoring::Part:
      poly->GetPointData()->SetScalars(partColorArray(permuted(*input.parts, order)));
      mapper->SetColorModeToDirectScalars();
      mapper->ScalarVisibilityOn();
      break;
    case CloudColoring::Height:
    {
      const std::vector<float> z = heights(points);
      colorByScalar(renderer, poly, mapper, z, "height (mm)",
                    options.range ? *options.range : finiteRange(z), options.showScalarBar);
      break;
    }
    case CloudColoring::Distance:
      colorByScalar(renderer, poly, mapper, permuted(*input.distances, order), "distance to mesh (mm)",
                    options.range ? *options.range : robustDistanceRange(*input.distances),
                    options.showScalarBar);
      break;
  }
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(options.pointSize);
  actor->GetProperty()->SetLighting(false);  // points have no normals: show the exact colours
  renderer->AddActor(actor);
  return actor;
}

// What a cached part was built from, compared by value: spans of bytes
// (small values and whole arrays), never copied into one string per build
// (a fresh 4 MB string each time cost page faults).
class InputBytes {
public:
  template <class T>
  InputBytes& add(const T* values, size_t count) {
    spans_.push_back({reinterpret_cast<const char*>(values), count * sizeof(T)});
    return *this;
  }
  template <class T>
  InputBytes& value(const T& v) {
    const char* bytes = reinterpret_cast<const char*>(&v);
    small_.insert(small_.end(), bytes, bytes + sizeof(T));
    return *this;
  }
  bool equals(const std::vector<char>& stored) const {
    size_t at = small_.size();
    if (stored.size() != size() || std::memcmp(stored.data(), small_.data(), at) != 0) return false;
    for (const auto& [data, bytes] : spans_) {
      if (std::memcmp(stored.data() + at, data, bytes) != 0) return false;
      at += bytes;
    }
    return true;
  }
  // Whether `stored` holds these bytes up to `bytes` (of small values first, then the spans).
  bool sameUpTo(const std::vector<char>& stored, size_t bytes) const {
    if (stored.size() != size() || bytes < small_.size() || std::memcmp(stored.data(), small_.data(), small_.size()) != 0)
      return false;
    size_t at = small_.size();
    for (const auto& [data, count] : spans_) {
      const size_t n = std::min(count, bytes - std::min(bytes, at));
      if (n && std::memcmp(stored.data() + at, data, n) != 0) return false;
      at += count;
    }
    return true;
  }
  // Writes these bytes over `stored` (of the same size): no fresh 4 MB.
  void copyInto(std::vector<char>& stored) const {
    stored.resize(size());
    std::memcpy(stored.data(), small_.data(), small_.size());
    size_t at = small_.size();
    for (const auto& [data, bytes] : spans_) {
      std::memcpy(stored.data() + at, data, bytes);
      at += bytes;
    }
  }
  size_t size() const {
    size_t n = small_.size();
    for (const auto& span : spans_) n += span.second;
    return n;
  }
  std::vector<char> copy() const {
    std::vector<char> out(small_);
    out.reserve(size());
    for (const auto& [data, bytes] : spans_) out.insert(out.end(), data, data + bytes);
    return out;
  }

private:
  std::vector<char> small_;
  std::vector<std::pair<const char*, size_t>> spans_;
};

// The part labels come last: inputs equal up to shapeBytes differ in colours only.
InputBytes pointActorInputs(const CloudViewInput& input, const CloudViewOptions& options, size_t& shapeBytes) {
  InputBytes in;
  in.value('c').value(options.coloring).value(options.pointSize).value(options.showScalarBar);
  in.value(options.range ? *options.range : std::array<double, 2>{-1, -2});
  in.add(input.points->data(), input.points->size());
  shapeBytes = in.size();
  if (options.coloring == CloudColoring::Part) in.add(input.parts->data(), input.parts->size());
  if (options.coloring == CloudColoring::Distance) in.add(input.distances->data(), input.distances->size());
  return in;
}

InputBytes landmarkInputs(const Landmark& landmark, size_t index, const CloudViewOptions& options) {
  InputBytes in;
  in.value('l').value(index).value(landmark.position).value(landmark.confidence);
  in.value(options.landmarkRadiusMm).value(options.showLandmarkNames);
  return in;
}

InputBytes removedInputs(const std::vector<Vec3>& removed, float pointSize) {
  InputBytes in;
  in.value('r').value(pointSize).add(removed.data(), removed.size());
  return in;
}

}  // namespace

struct CloudViewCache::Impl {
  struct Entry {
    std::vector<char> inputs;
    std::vector<vtkSmartPointer<vtkProp>> props;
  };
  vtkRenderer* renderer = nullptr;
  bool enabled = false;
  std::vector<Entry> entries;  // of the last build
  std::vector<Entry> used;     // of the build in progress

  // Puts back the props cached for the same inputs, or builds them (what
  // `build` adds to the renderer); returns the first.
  template <class Build>
  vtkProp* add(vtkRenderer* r, const InputBytes& inputs, Build build) {
    if (vtkProp* same = putBackSame(r, inputs)) return same;
    vtkPropCollection* props = r->GetViewProps();
    const int before = props->GetNumberOfItems();
    build();
    Entry e{enabled ? inputs.copy() : std::vector<char>{}, {}};
    for (int i = before; i < props->GetNumberOfItems(); ++i)
      e.props.emplace_back(vtkProp::SafeDownCast(props->GetItemAsObject(i)));
    used.push_back(std::move(e));
    return used.back().props.empty() ? nullptr : used.back().props.front();
  }

  // The cached props of the same inputs, put back; nullptr if none.
  vtkProp* putBackSame(vtkRenderer* r, const InputBytes& inputs) {
    Entry* e = find([&](const Entry& c) { return inputs.equals(c.inputs); });
    return e ? putBack(r, *e) : nullptr;
  }

  // The cached props whose inputs equal these up to `bytes`, put back after
  // `update` (given them) brings them to the rest; nullptr if none.
  template <class Update>
  vtkProp* update(vtkRenderer* r, const InputBytes& inputs, size_t bytes, Update change) {
    Entry* e = find([&](const Entry& c) { return inputs.sameUpTo(c.inputs, bytes); });
    if (!e) return nullptr;
    change(e->props);
    inputs.copyInto(e->inputs);
    return putBack(r, *e);
  }

private:
  template <class Match>
  Entry* find(Match match) {
    if (enabled)
      for (Entry& e : entries)
        if (!e.props.empty() && match(e)) return &e;
    return nullptr;
  }
  vtkProp* putBack(vtkRenderer* r, Entry& e) {
    for (vtkProp* p : e.props) r->AddViewProp(p);
    used.push_back(std::move(e));
    e.props.clear();
    return used.back().props.front();
  }
};

void removeViewPropsKeepingResources(vtkRenderer* renderer) {
  vtkPropCollection* props = renderer->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* p = props->GetNextProp(it)) p->RemoveConsumer(renderer);
  props->RemoveAllItems();
  renderer->Modified();
}

CloudViewCache::CloudViewCache() : impl_(std::make_unique<Impl>()) {}

CloudViewCache::~CloudViewCache() = default;

vtkActor* addCloudView(vtkRenderer* renderer, const CloudViewInput& input,
                       const CloudViewOptions& options, CloudViewCache* cache) {
  requireInput(renderer, "renderer");
  requireInput(input.points, "the point cloud");
  if (input.points->empty()) throwBadUsage("render: the point cloud is empty");
  const size_t count = input.points->size();
  if (options.coloring == CloudColoring::Part)
    requireSameCount(input.parts, input.parts ? input.parts->size() : 0, count, "part");
  if (options.coloring == CloudColoring::Distance)
    requireSameCount(input.distances, input.distances ? input.distances->size() : 0, count, "distance");
  CloudViewCache::Impl scratch;  // no cache: everything is built
  CloudViewCache::Impl& parts = cache ? *cache->impl_ : scratch;
  if (parts.renderer != renderer) parts.entries.clear();
  parts.renderer = renderer;
  parts.enabled = cache != nullptr;
  parts.used.clear();
  size_t shapeBytes = 0;
  const InputBytes pointInputs = pointActorInputs(input, options, shapeBytes);
  // A rerun that relabels points (segment, after a landmark drop) keeps the
  // cloud's actor and mapper, with the new colours: a new mapper allocated and
  // cleared its splat buffers and textures afresh (docs/performance.md).
  const bool reused = parts.putBackSame(renderer, pointInputs) ||
                      (options.coloring == CloudColoring::Part &&
                       parts.update(renderer, pointInputs, shapeBytes, [&](const auto& props) {
                         for (vtkProp* p : props)
                           if (auto* a = vtkActor::SafeDownCast(p)) setPartColours(a, input);
                       }));
  if (!reused) parts.add(renderer, pointInputs, [&] { addPointActor(renderer, input, options); });
  // The cloud's actor (a Height or Distance colouring adds its scalar bar too, maybe first).
  vtkActor* actor = nullptr;
  for (vtkProp* p : parts.used.back().props)
    if ((actor = vtkActor::SafeDownCast(p))) break;
  if (options.showRemoved && input.removed && !input.removed->empty())
    parts.add(renderer, removedInputs(*input.removed, options.pointSize),
              [&] { addRemovedPoints(renderer, *input.removed, options.pointSize); });
  if (options.showLandmarks && input.landmarks && input.landmarks->valid) {
    const Landmarks& l = *input.landmarks;
    for (size_t i = 0; i < Landmarks::kCount; ++i) {
      if (!l.has(i) || (&l.at(i) == &l.neck && l.neck.confidence <= 0)) continue;
      parts.add(renderer, landmarkInputs(l.at(i), i, options),
                [&] { addLandmark(renderer, l.at(i), i, options); });
    }
  }
  parts.entries = std::move(parts.used);
  parts.used.clear();
  return actor;
}

}  // namespace sf::render
