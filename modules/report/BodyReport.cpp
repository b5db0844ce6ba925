#include "report/BodyReport.h"
#include "core/Error.h"
#include "core/ParallelFor.h"
#include "io/AtomicFile.h"
#include "io/PartsFile.h"
#include "bodyfile/BodyFile.h"
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>

namespace sf {
namespace {

QJsonArray array3(const Vec3& v) { return {double(v.x()), double(v.y()), double(v.z())}; }

QJsonArray matrixJson(const Mat4d& m) {
  QJsonArray rows;
  for (int r = 0; r < 4; ++r) rows.append(QJsonArray{m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return rows;
}

// Every landmark set on this body (the landmark step's and those the measure
// step found), by its Landmarks::kNames name.
QJsonObject landmarkJson(const BodyState& s) {
  const Landmarks& lm = *s.landmarks;
  const BodyFrame& f = *s.frame;
  QJsonObject out;
  for (size_t i = 0; i < Landmarks::kCount; ++i)
    if (lm.has(i)) out[Landmarks::kNames[i]] = array3(f.toScan(lm.at(i).position));
  return out;
}

QJsonObject confidenceJson(const Landmarks& lm) {
  return {{"left_armpit", lm.leftArmpit.confidence},
          {"right_armpit", lm.rightArmpit.confidence},
          {"crotch", lm.crotch.confidence},
          {"manual", lm.crotch.manual}};
}

// Each level as the scan-frame point where the horizontal section crosses the
// body's vertical axis, plus its height above the floor.
QJsonObject levelsJson(const BodyState& s) {
  QJsonObject out;
  for (const auto& [name, height] : s.measurements->levels) {
    const Vec3 onAxis(0.f, 0.f, float(height));
    out[QString::fromStdString(name)] =
        QJsonObject{{"height", height}, {"point", array3(s.frame->toScan(onAxis))}};
  }
  return out;
}

QJsonObject qualityJson(const RingStack& rings) {
  QJsonObject perPart;
  int total = 0, empty = 0, filled = 0, multi = 0, outliers = 0;
  float worstJump = 0;
  for (int p = 0; p < kPartCount; ++p) {
    const PartRings& part = rings.parts[size_t(p)];
    int partFilled = 0;
    for (const Ring& r : part.rings) {
      empty += r.quality.emptyRays;
      filled += r.quality.filledRays;
      partFilled += r.quality.filledRays;
      multi += r.quality.multiHitRays > 0;
      outliers += r.quality.radiusOutliers;
      worstJump = std::max(worstJump, r.quality.centreJump);
    }
    total += int(part.rings.size());
    perPart[kPartNames[size_t(p)]] = QJsonObject{
        {"rings", int(part.rings.size())},
        {"filled_ray_share",
         part.rings.empty() ? 0.0 : double(partFilled) / double(part.rings.size() * size_t(rings.rays))}};
  }
  return {{"rings", total},           {"rays_per_ring", rings.rays},
          {"empty_rays", empty},      {"filled_rays", filled},
          {"non_star_rings", multi},  {"radius_outliers", outliers},
          {"max_centre_jump_mm", double(worstJump)}, {"parts", perPart}};
}

}  // namespace

BodyFileMeta bodyFileMeta(const BodyState& s) {
  if (!s.mesh || !s.frame || !s.landmarks || !s.measurements)
    throw Error(ErrorKind::Internal, "no measured body mesh to write", s.name);
  BodyFileMeta meta;
  meta.fileToBody = s.frame->scanToBody;
  // The detected ones, and the measured ones the user placed by hand; the
  // others follow from them and the mesh.
  for (size_t i = 0; i < Landmarks::kCount; ++i) {
    const Landmark& l = s.landmarks->at(i);
    if (i < Landmarks::kDetectedCount || (l.manual && l.located)) meta.landmarks[Landmarks::kNames[i]] = l.position;
  }
  meta.levels = s.measurements->levels;
  for (const std::string& name : s.measurements->fromScan) meta.fromScan[name] = s.measurements->values.at(name);
  meta.density = s.measurements->density;
  meta.floorZ = floorHeight(s);
  meta.bustRingDeficit = s.measurements->bustRingDeficit;
  return meta;
}

namespace {
// One part per loaded point (the samples of a mesh scan), 255 for the removed ones.
std::vector<uint8_t> partsPerLoadedPoint(const BodyState& s) {
  if (!s.cleaning) return s.labels->labels;
  std::vector<uint8_t> out(s.cleaning->cause.size(), kNotBodyPart);
  size_t body = 0;
  for (size_t i = 0; i < out.size(); ++i)
    if (s.cleaning->cause[i] == uint8_t(PointCause::Body)) out[i] = s.labels->labels.at(body++);
  return out;
}
}  // namespace

std::vector<uint8_t> partsPerInputPoint(const BodyState& s) {
  if (!s.labels) throw Error(ErrorKind::Internal, "no part labels to write", s.name);
  const std::vector<uint8_t> loaded = partsPerLoadedPoint(s);
  if (s.sampleOfInputVertex.empty()) return loaded;
  std::vector<uint8_t> out;  // a mesh scan: the part of the sample standing for each vertex
  out.reserve(s.sampleOfInputVertex.size());
  for (uint32_t sample : s.sampleOfInputVertex) out.push_back(loaded.at(sample));
  return out;
}

std::string bodyReportJson(const BodyState& s) {
  QJsonObject root{{"scan", QString::fromStdString(s.scan.sourcePath)},
                   {"units", unitsName(s.scan.sourceUnits)}};
  if (s.frame) {
    root["scan_to_body"] = matrixJson(s.frame->scanToBody);
    root["stature_estimate"] = s.frame->stature;
  }
  if (s.landmarks && s.frame) {
    root["landmarks"] = landmarkJson(s);
    root["landmark_confidence"] = confidenceJson(*s.landmarks);
  }
  if (s.measurements) {
    QJsonObject m;
    for (const auto& [name, value] : s.measurements->values) m[QString::fromStdString(name)] = value;
    root["measurements"] = m;
    if (s.measurements->density > 0) root["density_kg_per_l"] = s.measurements->density;
    if (s.frame) root["levels"] = levelsJson(s);
  }
  if (s.cleaning) {
    root["removed"] = QJsonObject{{"floor", double(s.cleaning->count(PointCause::Floor))},
                                  {"outliers", double(s.cleaning->count(PointCause::Outlier))},
                                  {"objects", double(s.cleaning->count(PointCause::Object))}};
    root["noise_mm"] = s.cleaning->noiseMm;
  }
  if (s.labels) {
    QJsonArray counts;
    for (size_t c : s.labels->counts()) counts.append(double(c));
    QJsonArray names;
    for (const char* n : kPartNames) names.append(n);
    root["parts"] = QJsonObject{{"names", names}, {"counts", counts}};
  }
  if (s.mesh) {
    QJsonArray rings;
    for (int r : s.mesh->ringsPerPart) rings.append(r);
    root["mesh"] = QJsonObject{{"vertices", int(s.mesh->vertices.size())},
                               {"faces", int(s.mesh->faces.size())},
                               {"rays", s.mesh->rays},
                               {"rings_per_part", rings}};
  }
  if (s.rings) root["quality"] = qualityJson(*s.rings);
  QJsonArray warnings;
  for (const std::string& w : s.warnings) warnings.append(QString::fromStdString(w));
  root["warnings"] = warnings;
  QJsonObject timings;
  double total = 0;
  for (const auto& [step, ms] : s.timingsMs) {
    timings[QString::fromStdString(step)] = ms;
    total += ms;
  }
  timings["total"] = total;
  root["timings_ms"] = timings;
  return QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
}

BodyOutputs bodyOutputPaths(const std::string& dir, const std::string& stem, bool labels) {
  const std::string base = dir + "/" + stem;
  return {base + ".body.ply", base + ".report.json", labels ? base + ".parts" : std::string()};
}

void writeBodyOutputs(const BodyState& s, const BodyOutputs& out) {
  for (const std::string* path : {&out.mesh, &out.report, &out.parts})
    if (!path->empty()) io::ensureNotSameFile(s.scan.sourcePath, *path);
  // The report is made and flushed to disk while the body file is written
  // (each fsync waits for the disk), but renamed last: its presence marks a
  // finished body (batch skipping). A failure of either is rethrown here,
  // after both stopped; the report's temporary file is then removed.
  io::AtomicFile report(out.report);
  parallelFor(2, [&](size_t task) {
    if (task == 1) {
      report.write(bodyReportJson(s));
      report.sync();
      return;
    }
    writeBodyFile(out.mesh, *s.mesh, bodyFileMeta(s));
    if (!out.parts.empty()) io::writeParts(out.parts, partsPerInputPoint(s));
  });
  report.commit();
}

}  // namespace sf
