#include "shapefactor/FitShard.h"
#include "core/Error.h"
#include "io/AtomicFile.h"
#include "io/FileBuffer.h"
#include "io/ReadOptions.h"
#include "shapefactor/PopulationBody.h"
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstring>
#include <limits>
#include <algorithm>
#include <unordered_set>

namespace sf::shapefactor {
namespace {

constexpr char kMagic[8] = {'S', 'F', 'S', 'H', 'A', 'R', 'D', '\n'};
constexpr uint32_t kFlagMeasureReference = 1, kFlagCalibrateSizes = 2, kFlagReferenceBody = 4;
constexpr uint32_t kKnownFlags = 7;
// Bounds far above real fits (about 20k vertices, 4 sizes) that keep every
// product below in range.
constexpr uint32_t kMaxRays = 100'000, kMaxRingsPerPart = 100'000, kMaxSizes = 16;
constexpr uint32_t kMaxNameLength = 4096;

constexpr uint64_t kFnvOffset = 14695981039346656037ull, kFnvPrime = 1099511628211ull;

void hashBytes(uint64_t& h, const void* data, size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) h = (h ^ bytes[i]) * kFnvPrime;
}

void hashInt(uint64_t& h, int64_t value) {
  unsigned char bytes[8];
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<unsigned char>(uint64_t(value) >> (8 * i));
  hashBytes(h, bytes, 8);
}

// Appends little-endian values whatever the machine's byte order.
class ByteWriter {
public:
  void u8(uint8_t v) { out_.push_back(char(v)); }
  void u32(uint32_t v) { unsignedBytes(v, 4); }
  void u64(uint64_t v) { unsignedBytes(v, 8); }
  void f64(double v) {
    uint64_t bits;
    std::memcpy(&bits, &v, 8);
    u64(bits);
  }
  void text(const std::string& s) {
    u32(uint32_t(s.size()));
    out_ += s;
  }
  void zeros(size_t count) { out_.append(8 * count, '\0'); }
  void doubles(const std::vector<double>& values) {
    for (double v : values) f64(v);
  }
  void points(const std::vector<Vec3>& values) {
    for (const Vec3& p : values)
      for (int axis = 0; axis < 3; ++axis) f64(double(p[axis]));
  }
  std::string& bytes() { return out_; }

private:
  void unsignedBytes(uint64_t v, int count) {
    for (int i = 0; i < count; ++i) out_.push_back(char((v >> (8 * i)) & 0xff));
  }
  std::string out_;
};

// Reads what ByteWriter wrote; every read and every count is checked against
// the bytes left, so a truncated or hostile file stops with BadInput.
class ByteReader {
public:
  ByteReader(std::string_view bytes, const std::string& name) : bytes_(bytes), name_(name) {}

  uint32_t u32(const char* what) { return uint32_t(unsignedBytes(4, what)); }
  uint64_t u64(const char* what) { return unsignedBytes(8, what); }
  double f64(const char* what) {
    const uint64_t bits = u64(what);
    double v;
    std::memcpy(&v, &bits, 8);
    if (!std::isfinite(v)) fail(std::string(what) + " holds a value that is not a number");
    return v;
  }
  std::string text(const char* what) {
    const uint32_t length = u32(what);
    if (length == 0 || length > kMaxNameLength)
      fail(std::string(what) + " must be 1.." + std::to_string(kMaxNameLength) + " bytes long");
    need(length, what);
    std::string s(bytes_.substr(pos_, length));
    pos_ += length;
    return s;
  }
  // `count` values of `bytesEach` must fit in what is left (no allocation before).
  size_t count(uint64_t count, size_t bytesEach, const char* what) {
    if (count > (bytes_.size() - pos_) / bytesEach) truncated(what);
    return size_t(count);
  }
  std::vector<double> doubles(size_t n, const char* what) {
    count(n, 8, what);
    std::vector<double> out(n);
    for (double& v : out) v = f64(what);
    return out;
  }
  std::vector<Vec3> points(size_t n, const char* what) {
    count(n, 24, what);
    std::vector<Vec3> out(n);
    for (Vec3& p : out)
      for (int axis = 0; axis < 3; ++axis) {
        const double v = f64(what);
        // Points are floats written as doubles: anything else is damage.
        if (std::fabs(v) > FLT_MAX || double(float(v)) != v)
          fail(std::string(what) + " holds a coordinate that is not a float value");
        p[axis] = float(v);
      }
    return out;
  }
  void skip(size_t n) {
    need(n, "the header");
    pos_ += n;
  }
  uint8_t u8(const char* what) { return uint8_t(unsignedBytes(1, what)); }
  bool atEnd() const { return pos_ == bytes_.size(); }
  [[noreturn]] void fail(const std::string& problem) const {
    throwBadInput(name_, "corrupt fit shard: " + problem, "write the shard again with shapefactor fit --partial");
  }

private:
  void need(size_t n, const char* what) const {
    if (n > bytes_.size() - pos_) truncated(what);
  }
  [[noreturn]] void truncated(const char* what) const {
    throwBadInput(name_, std::string("truncated fit shard: the file ends inside ") + what,
                  "copy or write the shard again (shapefactor fit --partial)");
  }
  uint64_t unsignedBytes(int n, const char* what) {
    need(size_t(n), what);
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= uint64_t(static_cast<unsigned char>(bytes_[pos_ + size_t(i)])) << (8 * i);
    pos_ += size_t(n);
    return v;
  }
  std::string_view bytes_;
  const std::string& name_;
  size_t pos_ = 0;
};

// Rays, rings and vertex count of the layout; part offsets derived as the mesh
// step lays the parts out (rings x rays, then two cap centres).
BodyMesh readLayout(ByteReader& in) {
  BodyMesh layout;
  const uint32_t rays = in.u32("the ray count");
  if (rays == 0 || rays > kMaxRays) in.fail("the ray count must be 1.." + std::to_string(kMaxRays));
  layout.rays = int(rays);
  uint64_t total = 0;
  for (int p = 0; p < kPartCount; ++p) {
    const uint32_t rings = in.u32("the rings per part");
    if (rings > kMaxRingsPerPart) in.fail("a part has more than " + std::to_string(kMaxRingsPerPart) + " rings");
    layout.ringsPerPart[size_t(p)] = int(rings);
    layout.partOffset[size_t(p)] = int(total);
    total += uint64_t(rings) * rays + 2;
    if (total > uint64_t(io::ReadOptions{}.maxPoints)) in.fail("the ring layout has too many vertices");
  }
  const uint64_t vertices = in.u64("the vertex count");
  if (vertices != total)
    in.fail("the vertex count " + std::to_string(vertices) + " does not match the ring layout (" +
            std::to_string(total) + ")");
  in.count(vertices, 32, "the per-point sums");  // at least 4 doubles a point follow
  layout.vertices.assign(size_t(vertices), Vec3::Zero());
  return layout;
}

void readFaces(ByteReader& in, BodyMesh& layout, uint64_t faceCount, uint64_t expectedHash) {
  const size_t nv = layout.vertices.size();
  layout.faces.resize(in.count(faceCount, 12, "the faces"));
  for (Triangle& f : layout.faces)
    for (int32_t& index : f) {
      const uint32_t i = in.u32("the faces");
      if (i >= nv) in.fail("a face refers to vertex " + std::to_string(i) + " of " + std::to_string(nv));
      index = int32_t(i);
    }
  layout.part.resize(in.count(nv, 1, "the part labels"));
  for (uint8_t& part : layout.part) {
    const uint8_t p = in.u8("the part labels");
    if (p >= uint32_t(kPartCount)) in.fail("a vertex has part " + std::to_string(p));
    part = uint8_t(p);
  }
  if (topologyHash(layout) != expectedHash) in.fail("the faces do not match the topology hash");
}

std::vector<std::string> distinctNames(ByteReader& in, size_t n, const char* what) {
  std::vector<std::string> names(in.count(n, 5, what));
  std::unordered_set<std::string> seen;
  for (std::string& name : names) {
    name = in.text(what);
    if (!seen.insert(name).second) in.fail(std::string(what) + " name '" + name + "' appears twice");
  }
  return names;
}

// Parts one after the other, rings x rays then two cap centres each (the mesh
// step's layout, which is what a parsed shard assumes).
bool hasStandardOffsets(const BodyMesh& layout) {
  int64_t offset = 0;
  for (int p = 0; p < kPartCount; ++p) {
    if (layout.partOffset[size_t(p)] != offset) return false;
    offset += int64_t(layout.ringsPerPart[size_t(p)]) * layout.rays + 2;
  }
  return offset == int64_t(layout.vertices.size());
}

void checkSameOptions(const FitOptions& a, const FitOptions& b, const std::string& otherName) {
  if (a.mode != b.mode || a.ridge != b.ridge || a.measureReference != b.measureReference ||
      a.calibrateSizes != b.calibrateSizes || a.reference != b.reference ||
      a.measure.density != b.measure.density)
    throwBadInput(otherName,
                  "the shard was written with other fit options (--mode, --ridge, --reference) or "
                  "from bodies of another density (process --density)",
                  "every part of a split fit needs the same options");
}

}  // namespace

uint64_t shardChecksum(std::string_view bytes) {
  uint64_t h = kFnvOffset;
  hashBytes(h, bytes.data(), bytes.size());
  return h;
}

uint64_t topologyHash(const BodyMesh& layout) {
  uint64_t h = kFnvOffset;
  hashInt(h, layout.rays);
  for (int rings : layout.ringsPerPart) hashInt(h, rings);
  hashInt(h, int64_t(layout.vertices.size()));
  for (const Triangle& f : layout.faces)
    for (int32_t i : f) hashInt(h, i);
  for (uint8_t p : layout.part) hashInt(h, p);
  return h;
}

FitShard::FitShard(FitAccumulator sums, FitOptions options)
    : sums_(std::move(sums)), options_(std::move(options)) {
  if (options_.reference != sums_.referenceName())
    throw Error(ErrorKind::Internal, "shard options name another reference than its sums",
                options_.reference);
}

std::string FitShard::encode() const {
  const FitAccumulator& a = sums_;
  const BodyMesh& layout = a.layout_;
  if (layout.part.size() != layout.vertices.size() || !hasStandardOffsets(layout))
    throw Error(ErrorKind::Internal, "a shard needs a mesh layout with a part per vertex and parts in order");
  ByteWriter out;
  out.bytes().append(kMagic, sizeof kMagic);
  out.u32(kShardFormatVersion);
  out.u32(uint32_t(a.m_));
  out.u32(uint32_t(layout.rays));
  for (int rings : layout.ringsPerPart) out.u32(uint32_t(rings));
  out.u64(layout.vertices.size());
  out.u64(layout.faces.size());
  out.u64(topologyHash(layout));
  out.u64(uint64_t(a.n_));
  out.u32(options_.mode == FitMode::Paper ? 1 : 0);
  out.u32((options_.measureReference ? kFlagMeasureReference : 0) |
          (options_.calibrateSizes ? kFlagCalibrateSizes : 0) |
          (a.hasReferenceBody() ? kFlagReferenceBody : 0));
  out.f64(options_.ridge);
  out.f64(options_.measure.density);
  out.text(a.referenceName_);
  for (const std::string& size : a.sizes_) out.text(size);
  for (const Triangle& f : layout.faces)
    for (int32_t i : f) out.u32(uint32_t(i));
  for (uint8_t p : layout.part) out.u8(p);
  // An empty accumulator is all zeros (also one whose bodies were all removed).
  const bool empty = a.n_ == 0;
  const auto doubles = [&](const std::vector<double>& values, size_t count) {
    if (empty) out.zeros(count);
    else out.doubles(values);
  };
  doubles(a.shiftG_, a.m_);
  if (empty) out.zeros(3 * a.points_);
  else out.points(a.shiftV_);
  for (const auto* sums : {&a.sumG_, &a.sumGG_, &a.sumV_, &a.sumVG_, &a.sumVV_, &a.minG_, &a.maxG_})
    doubles(*sums, sums->size());
  if (a.hasReferenceBody()) {
    out.points(a.referencePoints_);
    out.doubles(a.referenceG_);
  }
  for (const std::string& member : a.members_) out.text(member);
  out.u64(shardChecksum(out.bytes()));
  return std::move(out.bytes());
}

void FitShard::write(const std::string& path) const {
  io::AtomicFile file(path);
  file.write(encode());
  file.commit();
}

FitShard FitShard::parse(std::string_view bytes, const std::string& name) {
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throwBadInput(name, "not a ShapeFactor fit shard (no SFSHARD magic)",
                  "shards are written by shapefactor fit --partial");
  if (bytes.size() < sizeof kMagic + 8) throwBadInput(name, "truncated fit shard: no checksum");
  const std::string_view body = bytes.substr(0, bytes.size() - 8);
  if (shardChecksum(body) != ByteReader(bytes.substr(body.size()), name).u64("the checksum"))
    throwBadInput(name, "the fit shard is truncated or damaged (checksum mismatch)",
                  "copy or write the shard again (shapefactor fit --partial)");
  ByteReader in(body, name);
  in.skip(sizeof kMagic);
  const uint32_t version = in.u32("the format version");
  if (version != uint32_t(kShardFormatVersion))
    throwBadInput(name, "fit shard format version " + std::to_string(version) + " (this build reads version " +
                            std::to_string(kShardFormatVersion) + ")",
                  "write the shards and merge them with one version of shapefactor");
  const uint32_t m = in.u32("the size count");
  if (m == 0 || m > kMaxSizes) in.fail("the size count must be 1.." + std::to_string(kMaxSizes));
  BodyMesh layout = readLayout(in);
  const uint64_t faceCount = in.u64("the face count");
  const uint64_t faceHash = in.u64("the topology hash");
  const uint64_t bodies = in.u64("the body count");
  if (bodies > uint64_t(INT_MAX)) in.fail("the body count is out of range");
  FitOptions options;
  const uint32_t mode = in.u32("the fit mode");
  if (mode > 1) in.fail("unknown fit mode " + std::to_string(mode));
  options.mode = mode == 1 ? FitMode::Paper : FitMode::Joint;
  const uint32_t flags = in.u32("the flags");
  if (flags & ~kKnownFlags) in.fail("unknown flags");
  options.measureReference = flags & kFlagMeasureReference;
  options.calibrateSizes = flags & kFlagCalibrateSizes;
  const bool referenceBody = flags & kFlagReferenceBody;
  options.ridge = in.f64("the ridge");
  if (options.ridge < 0) in.fail("the ridge is negative");
  options.measure.density = in.f64("the density");
  if (!(options.measure.density >= 0.5 && options.measure.density <= 2.0))
    in.fail("the density is outside 0.5..2 kg/L");
  options.reference = in.text("the reference name");
  std::vector<std::string> sizes = distinctNames(in, m, "the size names");
  readFaces(in, layout, faceCount, faceHash);

  FitAccumulator a(std::move(sizes), std::move(layout), options.reference);
  const size_t points = a.points_;
  a.shiftG_ = in.doubles(m, "the shift body's sizes");
  a.shiftV_ = in.points(points, "the shift body's points");
  a.sumG_ = in.doubles(m, "the sums of sizes");
  a.sumGG_ = in.doubles(size_t(m) * m, "the sums of size products");
  a.sumV_ = in.doubles(3 * points, "the sums of points");
  a.sumVG_ = in.doubles(3 * size_t(m) * points, "the sums of point-size products");
  a.sumVV_ = in.doubles(points, "the sums of squared points");
  a.minG_ = in.doubles(m, "the smallest sizes");
  a.maxG_ = in.doubles(m, "the largest sizes");
  if (referenceBody) {
    if (options.reference == "mean") in.fail("a reference body is stored but the reference is the mean");
    a.referencePoints_ = in.points(points, "the reference body's points");
    a.referenceG_ = in.doubles(m, "the reference body's sizes");
  }
  a.members_ = distinctNames(in, size_t(bodies), "the body names");
  if (!in.atEnd()) in.fail("bytes after the body names");
  const bool referenceIsMember =
      std::find(a.members_.begin(), a.members_.end(), options.reference) != a.members_.end();
  if (referenceIsMember != referenceBody)
    in.fail(referenceBody ? "the reference body is not one of the shard's bodies"
                          : "the reference body is one of the shard's bodies but is not stored");
  if (bodies == 0) {  // only zeros, as encode() writes an empty shard
    for (const auto* values : {&a.shiftG_, &a.sumG_, &a.sumGG_, &a.sumV_, &a.sumVG_, &a.sumVV_, &a.minG_, &a.maxG_})
      for (double v : *values)
        if (v != 0.0 || std::signbit(v)) in.fail("a shard without bodies holds non-zero sums");
    for (const Vec3& p : a.shiftV_)
      for (int axis = 0; axis < 3; ++axis)
        if (p[axis] != 0.f || std::signbit(p[axis])) in.fail("a shard without bodies holds a shift body");
  }
  a.n_ = int(bodies);
  a.shifted_ = bodies > 0;
  for (size_t k = 0; k < m; ++k) {
    if (bodies == 0) {
      a.minG_[k] = std::numeric_limits<double>::infinity();
      a.maxG_[k] = -std::numeric_limits<double>::infinity();
    } else if (a.minG_[k] > a.maxG_[k]) {
      in.fail("the smallest size " + a.sizes_[k] + " is above the largest");
    }
  }
  if (bodies == 0) a.shiftG_.clear(), a.shiftV_.clear();
  return FitShard(std::move(a), std::move(options));
}

FitShard FitShard::read(const std::string& path) {
  const io::FileBuffer file = io::FileBuffer::load(path);
  return parse(file.view(), path);
}

void FitShard::merge(const FitShard& other, const std::string& otherName) {
  checkSameOptions(options_, other.options_, otherName);
  sums_.merge(other.sums_, otherName);
}

FitShard FitShard::readAndMerge(const std::vector<std::string>& paths) {
  if (paths.empty()) throwBadUsage("no shards to merge");
  FitShard all = read(paths.front());
  for (size_t i = 1; i < paths.size(); ++i) all.merge(read(paths[i]), paths[i]);
  return all;
}

}  // namespace sf::shapefactor
