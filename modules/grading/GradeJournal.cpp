#include "grading/GradeJournal.h"
#include "core/Error.h"
#include "grading/DelimitedText.h"
#include "grading/GradeTable.h"
#include <sstream>

namespace sf::grading {

GradeJournal::GradeJournal(std::string path, std::string fingerprint, std::vector<std::string> sizes, bool fresh)
    : path_(std::move(path)), fingerprint_(std::move(fingerprint)), sizes_(std::move(sizes)) {
  if (!fresh) load();
  start();
}

void GradeJournal::load() {
  std::ifstream in(path_, std::ios::binary);
  if (!in) return;
  std::string first;
  std::getline(in, first);
  if (first != fingerprint_) return;
  std::ostringstream rest;
  rest << in.rdbuf();
  std::string text = rest.str();
  text.resize(text.find_last_of('\n') == std::string::npos ? 0 : text.find_last_of('\n') + 1);  // a cut last line
  const std::vector<TextRecord> records = splitRecords(text, ',');
  for (size_t i = 1; i < records.size(); ++i)  // record 0: the csv header
    if (auto row = parseGradeCsvFields(records[i].fields, sizes_)) finished_[row->id] = *row;
}

// Rewrites the journal with the kept rows, so that it holds no stale lines.
void GradeJournal::start() {
  out_.open(path_, std::ios::binary | std::ios::trunc);
  if (!out_) throwBadUsage("cannot write '" + path_ + "'", "is the output folder writable?");
  out_ << fingerprint_ << "\n" << gradeCsvHeader(sizes_);
  for (const auto& [id, row] : finished_) out_ << gradeCsvLine(row, sizes_);
  out_.flush();
}

const GradeRow* GradeJournal::finished(const std::string& id) const {
  const auto it = finished_.find(id);
  return it == finished_.end() ? nullptr : &it->second;
}

void GradeJournal::append(const GradeRow& row) {
  const std::string line = gradeCsvLine(row, sizes_);
  std::lock_guard<std::mutex> lock(mutex_);
  out_ << line;
  out_.flush();
  if (!out_) throw Error(ErrorKind::Internal, "cannot append to the grading journal", path_, {}, "disk full?");
}

}  // namespace sf::grading
