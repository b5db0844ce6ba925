#include "BadCorpus.h"
#include "phantom/PhantomScan.h"
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace sf::robust {
namespace {

using Points = std::vector<Vec3>;

void writeBytes(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

std::string plyHeader(const char* format, size_t declared) {
  return std::string("ply\nformat ") + format + " 1.0\nelement vertex " + std::to_string(declared) +
         "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
}

// Binary little-endian float xyz; `declared` may differ from points.size().
std::string plyBinary(const Points& points, size_t declared, const char* format = "binary_little_endian") {
  std::string bytes = plyHeader(format, declared);
  const size_t header = bytes.size();
  bytes.resize(header + points.size() * 12);
  for (size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) std::memcpy(&bytes[header + i * 12 + size_t(k) * 4], &points[i][k], 4);
  return bytes;
}

std::string plyBinary(const Points& points) { return plyBinary(points, points.size()); }

std::string plyAscii(const Points& points, size_t declared) {
  std::string text = plyHeader("ascii", declared);
  for (const Vec3& p : points)
    text += std::to_string(p.x()) + ' ' + std::to_string(p.y()) + ' ' + std::to_string(p.z()) + '\n';
  return text;
}

struct Body {
  Points points;                 // body frame: mm, Z up, floor 0, faces -Y
  std::vector<uint8_t> parts;    // Part per point
  float stature = 0;
};

Body makeBody(double armAbductionDeg = 24.0) {
  ScanOptions o;
  o.points = 60000;
  o.seed = 7;
  o.shape.armAbductionDeg = armAbductionDeg;
  PhantomScan scan = makePhantomScan(PhantomSizes{}, o);
  Body body{scan.truth.bodyPoints, scan.truth.labels.labels, 0};
  for (const Vec3& p : body.points) body.stature = std::max(body.stature, p.z());
  return body;
}

Points keep(const Body& body, bool (*wanted)(const Vec3&, uint8_t, float)) {
  Points out;
  for (size_t i = 0; i < body.points.size(); ++i)
    if (wanted(body.points[i], body.parts[i], body.stature)) out.push_back(body.points[i]);
  return out;
}

Points transformed(Points points, const Eigen::Matrix3f& rotation, const Vec3& shift, float scale = 1) {
  for (Vec3& p : points) p = scale * (rotation * p + shift);
  return points;
}

// Arms rotated about the shoulder onto the torso's side: no armpit gap at all.
Points armsPressed(const Body& body) {
  Points out = body.points;
  for (uint8_t arm : {uint8_t(Part::LeftArm), uint8_t(Part::RightArm)}) {
    Vec3 shoulder(0, 0, 0);
    float top = 0;
    for (size_t i = 0; i < out.size(); ++i)
      if (body.parts[i] == arm && out[i].z() > top) top = out[i].z(), shoulder = out[i];
    const float side = shoulder.x() > 0 ? 1.f : -1.f;
    const float angle = side * float(14.0 * M_PI / 180.0);  // 10 deg abduction -> 4 deg adduction
    const Eigen::Matrix3f towardBody = Eigen::AngleAxisf(angle, Vec3::UnitY()).toRotationMatrix();
    for (size_t i = 0; i < out.size(); ++i)
      if (body.parts[i] == arm) out[i] = towardBody * (out[i] - shoulder) + shoulder;
  }
  return out;
}

Points randomCloud(size_t n, uint32_t seed, Vec3 (*shape)(std::mt19937&)) {
  std::mt19937 rng(seed);
  Points out(n);
  for (Vec3& p : out) p = shape(rng);
  return out;
}

float uniform(std::mt19937& rng, float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); }

Vec3 onPlane(std::mt19937& rng) { return {uniform(rng, -800, 800), uniform(rng, -800, 800), 0.f}; }
Vec3 onSphere(std::mt19937& rng) {
  Vec3 d(std::normal_distribution<float>()(rng), std::normal_distribution<float>()(rng),
         std::normal_distribution<float>()(rng));
  return d.normalized() * 850.f + Vec3(0, 0, 850);
}
Vec3 onBox(std::mt19937& rng) {  // a box of 500 x 300 x 1700 mm: a person's bounding box
  Vec3 p(uniform(rng, -250, 250), uniform(rng, -150, 150), uniform(rng, 0, 1700));
  const int face = int(uniform(rng, 0, 3));
  const float sign = uniform(rng, 0, 1) < 0.5f ? -1.f : 1.f;
  if (face == 0) p.x() = 250 * sign;
  else if (face == 1) p.y() = 150 * sign;
  else p.z() = sign < 0 ? 0.f : 1700.f;
  return p;
}

std::string garbage(size_t n, uint32_t seed, const std::string& prefix = {}) {
  std::mt19937 rng(seed);
  std::string bytes = prefix;
  while (bytes.size() < n) bytes += char(rng() & 0xff);
  return bytes;
}

class CorpusWriter {
public:
  explicit CorpusWriter(fs::path dir) : dir_(std::move(dir)) { fs::create_directories(dir_); }

  void add(const std::string& name, const std::string& file, const std::string& bytes, Expect expect,
           std::string reason, std::string note = {}) {
    const fs::path path = dir_ / fs::u8path(file);
    fs::create_directories(path.parent_path());
    writeBytes(path, bytes);
    record(name, path, expect, std::move(reason), std::move(note));
  }
  // `assumed`: the note a usable body's run must print ("" for none).
  void addBody(const std::string& name, const std::string& file, const std::string& bytes,
               Expect expect, float stature, std::string assumed, std::string note) {
    add(name, file, bytes, expect, std::move(assumed), std::move(note));
    if (expect == Expect::Usable) entries_.back().statureMm = stature;
  }
  void record(const std::string& name, const fs::path& path, Expect expect, std::string reason,
              std::string note = {}) {
    entries_.push_back({name, path.string(), expect, std::move(reason), std::move(note)});
  }
  const fs::path& dir() const { return dir_; }
  std::vector<CorpusEntry> entries() && { return std::move(entries_); }

private:
  fs::path dir_;
  std::vector<CorpusEntry> entries_;
};

void addBrokenFiles(CorpusWriter& c, const Body& body) {
  const Points few(body.points.begin(), body.points.begin() + 2000);
  c.add("empty", "empty.ply", "", Expect::BadData, "file is empty");
  c.add("zero-points", "zero-points.ply", plyBinary({}), Expect::BadData, "0 points");
  std::string truncated = plyBinary(body.points);
  truncated.resize(truncated.size() / 2 + 5);
  c.add("truncated-binary", "truncated-binary.ply", truncated, Expect::BadData, "truncated");
  c.add("count-larger", "count-larger.ply", plyAscii(few, few.size() + 500), Expect::BadData, "truncated");
  c.add("count-smaller", "count-smaller.ply", plyBinary(body.points, body.points.size() / 2),
        Expect::BadData, "unexpected data after the declared elements", "bytes after the declared vertices: the header and the data disagree");
  c.add("wrong-endianness", "wrong-endianness.ply",
        plyBinary(body.points, body.points.size(), "binary_big_endian"), Expect::BadData,
        "NaN or infinite", "little-endian floats read as big-endian: NaNs among them");
  Points nan = body.points;
  nan[100].y() = std::numeric_limits<float>::quiet_NaN();
  c.add("nan", "nan.ply", plyBinary(nan), Expect::BadData, "NaN or infinite coordinates (first: point 100)");
  Points inf = body.points;
  inf[200].z() = std::numeric_limits<float>::infinity();
  c.add("inf", "inf.ply", plyBinary(inf), Expect::BadData, "NaN or infinite coordinates (first: point 200)");
  c.add("duplicates-only", "duplicates-only.ply", plyBinary(Points(5000, Vec3(100, 200, 900))),
        Expect::BadData, "the largest extent of the scan is 0", "all points identical: no height");
  c.add("ten-points", "ten-points.ply", plyBinary(Points(few.begin(), few.begin() + 10)),
        Expect::BadData, "only 10 points");
  c.add("obj-faces-only", "faces-only.obj", "f 1 2 3\nf 2 3 4\nf 1 3 4\n", Expect::BadData, "no 'v' vertex lines");
  c.add("garbage-ply", "garbage.ply", garbage(50000, 1), Expect::BadData, "not a PLY file");
  c.add("garbage-stl", "garbage.stl", garbage(50000, 2), Expect::BadData, "not a valid STL file");
  c.add("garbage-obj", "garbage.obj", garbage(50000, 3), Expect::BadData, "not an OBJ file");
  c.add("garbage-pcd", "garbage.pcd", garbage(50000, 4), Expect::BadData, "not a PCD file");
  c.add("garbage-xyz", "garbage.xyz", garbage(50000, 5), Expect::BadData, "not a text point list");
  c.add("huge-declared-count", "huge-count.ply", plyBinary(few, 4'000'000'000ull), Expect::BadData,
        "header declares 4000000000 points", "refused from the header, before allocating");
  c.add("huge-stl-count", "huge-count.stl", garbage(84, 6, std::string(80, ' ') + "\xff\xff\xff\x7f"),
        Expect::BadData, "declares 2147483647 triangles");
}

void addNonBodies(CorpusWriter& c) {
  c.add("plane", "plane.ply", plyBinary(randomCloud(20000, 1, onPlane)), Expect::BadData, "not shaped like a standing human");
  c.add("sphere", "sphere.ply", plyBinary(randomCloud(20000, 2, onSphere)), Expect::BadData, "not shaped like a standing human");
  c.add("box", "box.ply", plyBinary(randomCloud(20000, 3, onBox)), Expect::BadData, "no gap between the legs",
        "a person-sized box passes align's PCA shape test; landmarks refuse it");
}

void addBodies(CorpusWriter& c, const Body& body) {
  const Eigen::Matrix3f id = Eigen::Matrix3f::Identity();
  const Eigen::Matrix3f aboutX = Eigen::AngleAxisf(float(M_PI / 2), Vec3::UnitX()).toRotationMatrix();
  const Eigen::Matrix3f flip = Eigen::AngleAxisf(float(M_PI), Vec3::UnitY()).toRotationMatrix();
  Points two = body.points;
  for (const Vec3& p : body.points) two.push_back(p + Vec3(700, 0, 0));
  c.add("two-bodies", "two-bodies.ply", plyBinary(two), Expect::BadData, "not shaped like a standing human");
  c.addBody("lying-down", "lying-down.ply", plyBinary(transformed(body.points, aboutX, Vec3::Zero())),
        Expect::Usable, body.stature, "assumed up = the scan's -Y axis",
        "up = the direction of largest spread (PCA), whatever the file's axes");
  c.addBody("upside-down", "upside-down.ply", plyBinary(transformed(body.points, flip, Vec3::Zero())),
        Expect::Usable, body.stature, "assumed up = the scan's -Z axis",
        "head/feet told apart by the body's shape, not by the file's +Z");
  c.addBody("metres", "metres.ply", plyBinary(transformed(body.points, id, Vec3::Zero(), 0.001f)),
        Expect::Usable, body.stature, "assumed the scan is in m", "unit detection: a 1.7 high cloud is in metres");
  c.addBody("centimetres", "centimetres.ply", plyBinary(transformed(body.points, id, Vec3::Zero(), 0.1f)),
        Expect::Usable, body.stature, "assumed the scan is in cm", "unit detection: a 170 high cloud is in centimetres");
  c.add("one-arm-missing", "one-arm-missing.ply",
        plyBinary(keep(body, [](const Vec3&, uint8_t part, float) { return part != uint8_t(Part::LeftArm); })),
        Expect::BadData, "no gap between the left arm and the torso");
  c.add("cut-at-knees", "cut-at-knees.ply",
        plyBinary(keep(body, [](const Vec3& p, uint8_t, float stature) { return p.z() >= 0.28f * stature; })),
        Expect::BadData, "no gap between the legs");
  c.addBody("spaces-and-non-ascii", u8"dir with spaces/sc\u00e4n \u00e9t\u00e9 \u4f53.ply",
        plyBinary(body.points), Expect::Usable, body.stature, "", "paths are passed through untouched");
}

void addSpecialFiles(CorpusWriter& c) {
  const fs::path dirScan = c.dir() / "directory.ply";
  fs::create_directories(dirScan);
  c.record("directory-as-scan", dirScan, Expect::BadData, "not a regular file",
           "tests run as root, so chmod 000 cannot make a file unreadable: a directory stands in");
  const fs::path fifo = c.dir() / "fifo.ply";
  fs::remove(fifo);
  ::mkfifo(fifo.c_str(), 0600);
  c.record("fifo-as-scan", fifo, Expect::BadData, "not a regular file",
           "a FIFO with no writer: opening it must not block");
  c.record("missing-file", c.dir() / "does-not-exist.ply", Expect::BadData, "does not exist");
  c.add("unknown-extension", "scan.e57", "whatever", Expect::BadData, "unsupported file extension");
}

// manifest.tsv: one entry a line, so later test processes reuse the corpus.
void writeManifest(const fs::path& dir, const std::vector<CorpusEntry>& entries) {
  std::ofstream out(dir / "manifest.tsv");
  for (const CorpusEntry& e : entries)
    out << e.name << '\t' << fs::relative(fs::u8path(e.file), dir).u8string() << '\t' << int(e.expect)
        << '\t' << e.reason << '\t' << e.note << '\t' << e.statureMm << '\n';
}

std::vector<CorpusEntry> readManifest(const fs::path& dir) {
  std::ifstream in(dir / "manifest.tsv");
  std::vector<CorpusEntry> entries;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f(1);
    for (char ch : line) {
      if (ch == '\t') f.emplace_back();
      else f.back().push_back(ch);
    }
    if (f.size() != 6) continue;
    entries.push_back({f[0], (dir / fs::u8path(f[1])).string(), Expect(std::stoi(f[2])), f[3], f[4],
                       std::stod(f[5])});
  }
  return entries;
}

}  // namespace

std::vector<CorpusEntry> writeBadCorpus(const fs::path& dir) {
  CorpusWriter corpus(dir);
  const Body body = makeBody();
  addBrokenFiles(corpus, body);
  addNonBodies(corpus);
  addBodies(corpus, body);
  corpus.add("arms-pressed", "arms-pressed.ply", plyBinary(armsPressed(makeBody(10.0))),
                Expect::BadData, "left_arm", "refused late (mesh step, no rings on the arm): landmarks should refuse it");
  addSpecialFiles(corpus);
  std::vector<CorpusEntry> entries = std::move(corpus).entries();
  writeManifest(dir, entries);
  return entries;
}

const std::vector<CorpusEntry>& sharedBadCorpus(const fs::path& root) {
  static const std::vector<CorpusEntry> entries = [&] {
    const fs::path dir = root / "bad-corpus-v2";
    if (fs::exists(dir / "manifest.tsv")) return readManifest(dir);
    const fs::path scratch = root / ("bad-corpus-tmp-" + std::to_string(::getpid()));
    fs::remove_all(scratch);
    writeBadCorpus(scratch);
    std::error_code ec;
    fs::rename(scratch, dir, ec);  // another process may have won: use its copy
    fs::remove_all(scratch, ec);
    return readManifest(dir);
  }();
  return entries;
}

void writeHugePhantomPly(const fs::path& file, size_t points) {
  const Body body = makeBody();
  std::ofstream out(file, std::ios::binary);
  const std::string header = plyHeader("binary_little_endian", points);
  out.write(header.data(), std::streamsize(header.size()));
  std::mt19937 rng(11);
  std::normal_distribution<float> jitter(0.f, 1.f);
  std::vector<float> block;
  for (size_t done = 0; done < points;) {
    block.clear();
    for (size_t i = 0; i < body.points.size() && done < points; ++i, ++done) {
      const Vec3& p = body.points[i];
      for (int k = 0; k < 3; ++k) block.push_back(p[k] + jitter(rng));
    }
    out.write(reinterpret_cast<const char*>(block.data()), std::streamsize(block.size() * 4));
  }
}

}  // namespace sf::robust
