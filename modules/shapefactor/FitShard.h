#pragma once
// One part of a fit split over machines (docs/scale.md): the accumulated
// normal equations of some bodies (a FitAccumulator) with the fit options
// every part must share. `shapefactor fit --partial` writes one per job;
// `shapefactor fit --merge` reads any number, merges them and solves: the
// model is the one a single fit over all the bodies gives.
#include "shapefactor/FitAccumulator.h"
#include <string>
#include <string_view>
#include <vector>

namespace sf::shapefactor {

constexpr int kShardFormatVersion = 2;  // 2: the bodies' density

class FitShard {
public:
  // `options.reference` must be the accumulator's reference name.
  FitShard(FitAccumulator sums, FitOptions options);

  // The shard file's bytes (docs/scale.md: little-endian, checksummed).
  std::string encode() const;
  // Writes encode() atomically.
  void write(const std::string& path) const;

  // Parses a shard; `name` is what errors name. Every count is checked
  // against the bytes left before it sizes anything, so arbitrary bytes give
  // sf::Error(BadInput) and memory in proportion to the input.
  static FitShard parse(std::string_view bytes, const std::string& name);
  static FitShard read(const std::string& path);

  // Reads the shards one at a time into one (memory: two shards). Throws
  // BadInput naming the shard whose sizes, topology, options or bodies do not
  // fit with the first one's.
  static FitShard readAndMerge(const std::vector<std::string>& paths);

  // Adds `other`'s bodies; `otherName` is what errors name.
  void merge(const FitShard& other, const std::string& otherName);

  const FitAccumulator& sums() const { return sums_; }
  const FitOptions& options() const { return options_; }
  Model solve() const { return sums_.solve(options_); }

private:
  FitAccumulator sums_;
  FitOptions options_;
};

// 64-bit FNV-1a of the faces, parts and ring layout: equal for meshes of one
// topology (the shard's layout check).
uint64_t topologyHash(const BodyMesh& layout);
// The 64-bit FNV-1a of the bytes that ends a shard file (of all bytes before it).
uint64_t shardChecksum(std::string_view bytes);

}  // namespace sf::shapefactor
