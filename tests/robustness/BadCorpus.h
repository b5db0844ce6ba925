#pragma once
// The bad-input corpus (issue 6): scans a user may hand to `shapefactor
// process` that are broken, not a body, or a body in an unusual pose/unit.
// Generated (phantom bodies are megabytes), by the tests and by
// scripts/make-bad-corpus.sh for looking at them by hand.
#include <filesystem>
#include <string>
#include <vector>

namespace sf::robust {

enum class Expect {
  BadData,   // exit 3, one line naming the file and `reason`
  BadUsage,  // exit 2
  Usable,    // exit 0: the pipeline copes (see `note` for what it assumed)
};

struct CorpusEntry {
  std::string name;    // short id, also the test's label
  std::string file;    // path under the corpus directory
  Expect expect = Expect::BadData;
  std::string reason;  // a part of the error line the user must see (usable: of the note saying what was assumed)
  std::string note;    // why this outcome is the right one
  double statureMm = 0;  // Usable entries: the body's height, to check the result
};

// Writes every entry under `dir` (created) and returns them in order.
std::vector<CorpusEntry> writeBadCorpus(const std::filesystem::path& dir);

// The corpus of this build, generated once (atomically, so parallel test
// processes share it) under `root`.
const std::vector<CorpusEntry>& sharedBadCorpus(const std::filesystem::path& root);

// Binary little-endian PLY of n jittered copies of a phantom body (float xyz),
// written in blocks so the generator itself stays small in memory.
void writeHugePhantomPly(const std::filesystem::path& file, size_t points);

}  // namespace sf::robust
