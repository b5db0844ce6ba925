// A fit split into shards (written, read back, merged) gives the model of one
// fit over all the bodies; shards that do not belong together and damaged
// files are refused with BadInput.
#include "SyntheticPopulation.h"
#include "core/Error.h"
#include "shapefactor/FitShard.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace sf::shapefactor {
namespace {

using test::makePopulation;
using test::plainFit;

FitOptions fitOptions(const std::string& reference = "mean") {
  FitOptions options = plainFit(FitMode::Joint);
  options.reference = reference;
  return options;
}

// The bodies [first, last) of `pop` in one shard.
FitShard shardOf(const test::SyntheticPopulation& pop, size_t first, size_t last,
                 const FitOptions& options) {
  FitAccumulator sums(pop.sizes, pop.layout, options.reference);
  for (size_t b = first; b < last; ++b) sums.add("body" + std::to_string(b), pop.points[b], pop.g[b]);
  return FitShard(std::move(sums), options);
}

// Through the bytes, as a shard file would go.
FitShard roundTrip(const FitShard& shard, const std::string& name = "shard.acc") {
  return FitShard::parse(shard.encode(), name);
}

// Largest difference of reference points (mm) and factors (mm/mm).
std::pair<double, double> difference(const Model& a, const Model& b) {
  double points = 0, factors = 0;
  const ModelData &da = a.data(), &db = b.data();
  EXPECT_EQ(da.referencePoints.size(), db.referencePoints.size());
  for (size_t p = 0; p < da.referencePoints.size(); ++p)
    points = std::max(points, double((da.referencePoints[p] - db.referencePoints[p]).norm()));
  for (size_t i = 0; i < da.factors.size(); ++i)
    factors = std::max(factors, double(std::fabs(da.factors[i] - db.factors[i])));
  return {points, factors};
}

ErrorKind kindOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.kind();
  }
  return ErrorKind::Internal;  // nothing thrown: never the expected answer below
}

TEST(FitShard, ThreeShardsMergeIntoTheSingleFit) {
  const auto pop = makePopulation(45, 0.5, false);
  const FitOptions options = fitOptions();
  const Model single = shardOf(pop, 0, 45, options).solve();
  // Each shard is shifted by its own first body: the merge re-bases them.
  FitShard merged = roundTrip(shardOf(pop, 0, 10, options));
  merged.merge(roundTrip(shardOf(pop, 10, 30, options)), "b.acc");
  merged.merge(roundTrip(shardOf(pop, 30, 45, options)), "c.acc");
  const Model model = merged.solve();
  const auto [points, factors] = difference(single, model);
  EXPECT_LT(points, 1e-4);
  EXPECT_LT(factors, 1e-6);
  EXPECT_EQ(model.data().members, single.data().members);
  EXPECT_EQ(model.data().population.min, single.data().population.min);
  EXPECT_EQ(model.data().population.max, single.data().population.max);
  for (size_t i = 0; i < model.data().r2Fit.size(); ++i) {
    EXPECT_NEAR(model.data().r2Fit[i], single.data().r2Fit[i], 1e-5);
    EXPECT_NEAR(model.data().residualRms[i], single.data().residualRms[i], 1e-4);
  }
}

TEST(FitShard, FarApartShiftBodiesMergeExactly) {
  // Shards whose first bodies differ by metres and hundreds of mm of size.
  auto pop = makePopulation(30, 0.5, false);
  for (Vec3& p : pop.points[15]) p += Vec3(2000, -1500, 800);
  pop.g[15][0] += 400;
  const FitOptions options = fitOptions();
  const Model single = shardOf(pop, 0, 30, options).solve();
  FitShard merged = roundTrip(shardOf(pop, 15, 30, options));
  merged.merge(roundTrip(shardOf(pop, 0, 15, options)), "b.acc");
  const auto [points, factors] = difference(single, merged.solve());
  EXPECT_LT(points, 1e-3);
  EXPECT_LT(factors, 1e-6);
}

TEST(FitShard, MemberReferenceTravelsInItsShard) {
  const auto pop = makePopulation(30, 0.5, false);
  const FitOptions options = fitOptions("body20");
  const Model single = shardOf(pop, 0, 30, options).solve();
  FitShard merged = roundTrip(shardOf(pop, 0, 15, options));
  EXPECT_FALSE(merged.sums().hasReferenceBody());
  merged.merge(roundTrip(shardOf(pop, 15, 30, options)), "b.acc");
  ASSERT_TRUE(merged.sums().hasReferenceBody());
  const Model model = merged.solve();
  EXPECT_EQ(model.data().gRef, pop.g[20]);
  EXPECT_EQ(model.referenceMesh().vertices[3], pop.points[20][3]);
  EXPECT_LT(difference(single, model).second, 1e-6);
}

TEST(FitShard, WrittenFileReadsBackToTheSameModel) {
  const auto pop = makePopulation(20, 0.5, false);
  const FitShard shard = shardOf(pop, 0, 20, fitOptions());
  const std::string path = (std::filesystem::temp_directory_path() / "sf-test-shard.acc").string();
  shard.write(path);
  const Model read = FitShard::readAndMerge({path}).solve();
  std::filesystem::remove(path);
  const auto [points, factors] = difference(shard.solve(), read);
  EXPECT_EQ(points, 0.0);
  EXPECT_EQ(factors, 0.0);
  EXPECT_EQ(read.data().members.size(), 20u);
  EXPECT_EQ(read.data().density, shard.options().measure.density);
}

TEST(FitShard, EmptyShardMergesAsNothing) {
  const auto pop = makePopulation(20, 0.5, false);
  FitAccumulator none(pop.sizes, pop.layout);
  none.add("body0", pop.points[0], pop.g[0]);
  none.remove("body0", pop.points[0], pop.g[0]);  // shifted, but no body left
  FitShard merged = roundTrip(FitShard(std::move(none), fitOptions()));
  EXPECT_EQ(merged.sums().count(), 0);
  merged.merge(roundTrip(shardOf(pop, 0, 20, fitOptions())), "b.acc");
  const auto [points, factors] = difference(shardOf(pop, 0, 20, fitOptions()).solve(), merged.solve());
  EXPECT_LT(points, 1e-4);
  EXPECT_LT(factors, 1e-6);
}

// Found by fuzz_shard: -0.0 in an empty shard passed the all-zero check, and
// the shard did not encode back to its bytes.
TEST(FitShard, EmptyShardWithNegativeZeroIsRefused) {
  const auto pop = makePopulation(3, 0.5, false);
  std::string bytes = FitShard(FitAccumulator(pop.sizes, pop.layout), fitOptions()).encode();
  // The sign bit of the last squared-point sum (before the 2 x 3 min/max sizes).
  bytes[bytes.size() - 8 - 6 * 8 - 1] = char(0x80);
  const uint64_t sum = shardChecksum(std::string_view(bytes).substr(0, bytes.size() - 8));
  for (int i = 0; i < 8; ++i) bytes[bytes.size() - 8 + size_t(i)] = char((sum >> (8 * i)) & 0xff);
  EXPECT_EQ(kindOf([&] { FitShard::parse(bytes, "negative-zero.acc"); }), ErrorKind::BadInput);
}

TEST(FitShard, RefusesShardsThatDoNotBelongTogether) {
  const auto pop = makePopulation(20, 0.5, false);
  const FitOptions options = fitOptions();
  FitShard a = shardOf(pop, 0, 10, options);
  // The same bodies twice (a shard merged twice).
  EXPECT_EQ(kindOf([&] { a.merge(shardOf(pop, 5, 15, options), "b.acc"); }), ErrorKind::BadInput);
  // Other fit options.
  FitOptions paper = options;
  paper.mode = FitMode::Paper;
  EXPECT_EQ(kindOf([&] { a.merge(shardOf(pop, 10, 20, paper), "b.acc"); }), ErrorKind::BadInput);
  // Bodies processed with another density (their masses are not comparable).
  FitOptions denser = options;
  denser.measure.density = 1.1;
  EXPECT_EQ(kindOf([&] { a.merge(roundTrip(shardOf(pop, 10, 20, denser)), "b.acc"); }), ErrorKind::BadInput);
  // Other sizes.
  auto fewer = pop;
  fewer.sizes.pop_back();
  for (auto& g : fewer.g) g.pop_back();
  EXPECT_EQ(kindOf([&] { a.merge(shardOf(fewer, 10, 20, options), "b.acc"); }), ErrorKind::BadInput);
  // Another topology with the same vertex count: two faces turned.
  auto turned = pop;
  std::swap(turned.layout.faces[0][1], turned.layout.faces[0][2]);
  EXPECT_NE(topologyHash(turned.layout), topologyHash(pop.layout));
  EXPECT_EQ(kindOf([&] { a.merge(shardOf(turned, 10, 20, options), "b.acc"); }), ErrorKind::BadInput);
  // None of the refusals changed `a`.
  EXPECT_EQ(a.sums().count(), 10);
}

TEST(FitShard, DamagedFilesAreBadInput) {
  const auto pop = makePopulation(12, 0.5, false);
  const std::string bytes = shardOf(pop, 0, 12, fitOptions("body3")).encode();
  // Every truncation (the checksum, then the counts, stop it).
  for (size_t cut = 0; cut < bytes.size(); cut += 7)
    EXPECT_EQ(kindOf([&] { FitShard::parse(bytes.substr(0, cut), "cut.acc"); }), ErrorKind::BadInput) << cut;
  // A flipped bit anywhere.
  for (size_t at = 0; at < bytes.size(); at += 97) {
    std::string damaged = bytes;
    damaged[at] = char(damaged[at] ^ 0x10);
    EXPECT_EQ(kindOf([&] { FitShard::parse(damaged, "flip.acc"); }), ErrorKind::BadInput) << at;
  }
  std::string other = bytes;
  other[0] = 'X';
  try {
    FitShard::parse(other, "other.acc");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not a ShapeFactor fit shard"), std::string::npos) << e.what();
  }
}

// The fuzz seeds are written by scripts/make-fuzz-seeds.py from docs/scale.md
// alone: they must parse, and solve to what their made-up bodies say.
TEST(FitShard, SeedsWrittenFromTheDocumentedFormatParse) {
  const std::filesystem::path folder = std::filesystem::path(SF_TEST_SOURCE_DIR) / "fuzz" / "corpus" / "shard";
  int parsed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const FitShard shard = FitShard::parse(bytes, entry.path().string());
    EXPECT_EQ(shard.encode(), bytes) << entry.path();
    ++parsed;
    if (shard.sums().count() == 0) continue;
    FitOptions options = shard.options();
    options.measureReference = options.calibrateSizes = false;
    const Model model = FitShard(shard.sums(), options).solve();
    EXPECT_EQ(model.data().population.count, shard.sums().count());
    // Point p of body b is (10 p + b/4, 5 p - (b mod 3)/2, 1000 + p + 3b/4): its mean over the bodies.
    const double n = shard.sums().count();
    double meanB = 0;
    for (int b = 0; b < int(n); ++b) meanB += b / n;
    if (options.reference == "mean")
      EXPECT_NEAR(model.referenceMesh().vertices[4].x(), 40 + 0.25 * meanB, 1e-4) << entry.path();
    else
      EXPECT_EQ(model.data().gRef[0], 850.0 + 10 * 2 + 5 * 2);  // body2's bust
  }
  EXPECT_EQ(parsed, 3);
}

}  // namespace
}  // namespace sf::shapefactor
