// `shapefactor demo [--out DIR] [--bodies N]`: the whole method on built-in
// phantom scans, through the same code as `process` and `fit`: generate a
// population of scan files, process them, compare what the pipeline found with
// the phantoms' known truth, fit the shape-factor model and morph it.
#include "Command.h"
#include "ScanBatch.h"
#include "core/Error.h"
#include "io/PlyWriter.h"
#include "shapefactor/BodyFile.h"
#include "phantom/PhantomScan.h"
#include "phantom/PopulationSampler.h"
#include "shapefactor/LeaveOneOut.h"
#include "shapefactor/ModelFile.h"
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <iomanip>
#include <random>

namespace sf::cli {
namespace {

struct DemoBody {
  std::string scanPath;
  PhantomTruth truth;
};

// Scan-like files of a sampled population, each in its own scanner pose.
std::vector<DemoBody> writePhantomScans(const std::string& dir, int n, std::ostream& log) {
  std::filesystem::create_directories(dir);
  std::vector<DemoBody> bodies;
  std::mt19937 rng(2009);
  std::uniform_real_distribution<double> yaw(-180.0, 180.0);
  int index = 0;
  for (const PhantomSizes& sizes : samplePopulation(n, 2009)) {
    ScanOptions opt;
    opt.seed = uint64_t(++index);
    opt.yawDeg = yaw(rng);
    opt.yUp = index % 3 == 0;  // some scanners record Y up
    opt.translation = Vec3d(400.0 * std::sin(index), -300.0, 200.0 * index);
    PhantomScan scan = makePhantomScan(sizes, opt);
    char name[32];
    std::snprintf(name, sizeof name, "phantom%02d.scan.ply", index);
    const std::string path = dir + "/" + name;
    io::writePly(path, scan.cloud);
    bodies.push_back({path, std::move(scan.truth)});
    log << "  generated " << path << "\n";
  }
  return bodies;
}

QJsonObject readReport(const std::string& path) {
  QFile f(QString::fromStdString(path));
  if (!f.open(QIODevice::ReadOnly)) throw Error(ErrorKind::Internal, "report missing", path);
  return QJsonDocument::fromJson(f.readAll()).object();
}

void printComparison(const std::vector<DemoBody>& bodies, const std::string& outDir,
                     std::ostream& out) {
  const char* sizes[] = {"stature", "bust", "underbust", "waist", "hip", "crotch_height"};
  out << "\nSizes found by the pipeline minus the phantom's true sizes (mm):\n  body      ";
  for (const char* s : sizes) out << "  " << s;
  out << "\n";
  for (const DemoBody& b : bodies) {
    const std::string report = outDir + "/" + scanStem(b.scanPath) + ".report.json";
    if (!std::filesystem::exists(report)) continue;
    const QJsonObject m = readReport(report).value("measurements").toObject();
    char line[256];
    int pos = std::snprintf(line, sizeof line, "  %-9s", scanStem(b.scanPath).substr(0, 9).c_str());
    for (const char* s : sizes) {
      const auto truth = b.truth.measurements.get(s);
      const double diff = truth ? m.value(s).toDouble() - *truth : NAN;
      pos += std::snprintf(line + pos, sizeof line - size_t(pos), "  %*.1f", int(std::strlen(s)), diff);
    }
    out << line << "\n";
  }
}

// Fits the joint shape-factor model of the processed phantoms and morphs it to
// a small, a middle and a large request, each measured again.
void fitAndMorph(const std::vector<DemoBody>& bodies, const std::string& out, std::ostream& log) {
  std::vector<shapefactor::PopulationBody> population;
  for (const DemoBody& b : bodies) {
    const std::string mesh = out + "/bodies/" + scanStem(b.scanPath) + ".body.ply";
    if (std::filesystem::exists(mesh)) population.push_back(shapefactor::loadPopulationBody(mesh));
  }
  if (population.size() < 3) {
    log << "\nToo few bodies processed to fit a model.\n";
    return;
  }
  const std::vector<std::string> sizes = {"bust", "waist", "hip", "stature"};
  const shapefactor::Model model = shapefactor::fitBodies(population, sizes, {});
  shapefactor::writeModel(out + "/model.ply", model);
  log << "\nJoint shape-factor model of " << population.size() << " bodies (bust, waist, hip, "
      << "stature): " << out << "/model.ply\n";
  std::filesystem::create_directories(out + "/morphs");
  const std::map<std::string, std::map<std::string, double>> requests = {
      {"small", {{"bust", 840}, {"waist", 700}, {"hip", 930}, {"stature", 1580}}},
      {"middle", {{"bust", 920}, {"waist", 780}, {"hip", 1000}, {"stature", 1640}}},
      {"large", {{"bust", 1000}, {"waist", 860}, {"hip", 1070}, {"stature", 1700}}}};
  shapefactor::MorphOptions options;
  options.closedLoop = true;
  for (const auto& [name, request] : requests) {
    const shapefactor::MorphOutcome m = shapefactor::morphToSizes(model, request, options);
    const std::string path = out + "/morphs/" + name + ".obj";
    shapefactor::writeMorphFile(path, model, m.body);
    // What `shapefactor measure` reads on the written file.
    const Measurements measured = shapefactor::measureBodyFile(*readBodyFile(path), path);
    log << "  " << path << ":";
    for (const auto& [size, wanted] : request)
      log << "  " << size << " " << int(wanted) << " -> " << std::fixed << std::setprecision(1)
          << *measured.get(size);
    log << "\n";
    for (const std::string& w : m.warnings) log << "    warning: " << w << "\n";
  }
}

class DemoCommand : public Command {
public:
  std::string name() const override { return "demo"; }
  std::string summary() const override {
    return "the method on built-in phantom scans: process, fit, morph, with a summary";
  }
  std::string help() const override {
    return "usage: shapefactor demo [--out DIR] [--bodies N]\n"
           "  --out DIR     where scans, bodies and reports go (default demo-output)\n"
           "  --bodies N    phantom bodies drawn from the built-in population (default 8)\n";
  }
  int run(CommandContext& ctx) const override {
    ArgumentList& args = ctx.args();
    const std::string out = args.option("--out").value_or("demo-output");
    const int n = std::atoi(args.option("--bodies").value_or("8").c_str());
    args.finish();
    if (n < 2 || n > 500) throwBadUsage("--bodies must be between 2 and 500");

    ctx.out() << "ShapeFactor demo: " << n << " phantom bodies (sizes drawn from the ANSUR II "
              << "female statistics)\n";
    const std::vector<DemoBody> bodies = writePhantomScans(out + "/scans", n, ctx.out());
    std::vector<std::string> scans;
    for (const DemoBody& b : bodies) scans.push_back(b.scanPath);

    Pipeline pipeline(ctx.registry());
    ScanBatchOptions opt;
    opt.outDir = out + "/bodies";
    opt.force = true;
    std::filesystem::create_directories(opt.outDir);
    int failed = 0;
    processScans(scans, pipeline, opt, [&](const ScanOutcome& o, int done, int total) {
      ctx.out() << "  [" << done << "/" << total << "] " << scanStem(o.scan) << ": "
                << (o.status == ScanOutcome::Status::Failed ? "FAILED: " : "") << o.message << "\n";
      failed += o.status == ScanOutcome::Status::Failed;
    });
    printComparison(bodies, opt.outDir, ctx.out());
    fitAndMorph(bodies, out, ctx.out());
    ctx.out() << "\nOutputs in " << out << "/: scans/, bodies/ (<stem>.body.ply, "
              << "<stem>.report.json), model.ply (+ model.json), morphs/\n"
              << "Next: build/release/bin/shapefactor-studio " << out
              << "   (the scans, their landmarks and contours, and the fitted model's heatmap and morph views)\n";
    return failed ? 1 : 0;
  }
};

}  // namespace

std::unique_ptr<Command> makeDemoCommand() { return std::make_unique<DemoCommand>(); }

}  // namespace sf::cli
