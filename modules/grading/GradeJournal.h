#pragma once
// DIR/.grade-state: the rows graded so far, one grade.csv line each, appended
// (and flushed) as they finish, under a first line naming the inputs and
// options. A run killed half-way, or run again unchanged, takes the finished
// rows from it; other inputs or options (or --force) start it afresh.
#include "grading/Grader.h"
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace sf::grading {

class GradeJournal {
public:
  // Reads the rows of an existing journal with the same `fingerprint` (unless
  // `fresh`), then keeps it open for appending.
  GradeJournal(std::string path, std::string fingerprint, std::vector<std::string> sizes, bool fresh);

  // The finished row of `id` from an earlier run, if any.
  const GradeRow* finished(const std::string& id) const;
  // Thread-safe; throws Internal if the journal cannot be written.
  void append(const GradeRow& row);

private:
  void load();
  void start();

  std::string path_, fingerprint_;
  std::vector<std::string> sizes_;
  std::map<std::string, GradeRow> finished_;
  std::ofstream out_;
  std::mutex mutex_;
};

}  // namespace sf::grading
