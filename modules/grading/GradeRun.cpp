#include "grading/GradeRun.h"
#include "core/Error.h"
#include "grading/DelimitedText.h"
#include "grading/GradeJournal.h"
#include "grading/GradeTable.h"
#include "io/AtomicFile.h"
#include "shapefactor/BodyFile.h"
#include "shapefactor/ModelFile.h"
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <ostream>
#include <thread>

namespace sf::grading {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

QString qs(const std::string& s) { return QString::fromStdString(s); }

QJsonArray stringArray(const std::vector<std::string>& items) {
  QJsonArray a;
  for (const std::string& s : items) a.append(qs(s));
  return a;
}

QJsonObject numberObject(const std::map<std::string, double>& values) {
  QJsonObject o;
  for (const auto& [k, v] : values) o[qs(k)] = v;
  return o;
}

QJsonObject gapJson(const GapStatistics& g) {
  return {{"rows", g.rows}, {"mean_mm", g.mean}, {"median_mm", g.median}, {"p95_mm", g.p95},
          {"max_mm", g.max}, {"mean_abs_per_size_mm", numberObject(g.meanAbsPerSize)},
          {"max_abs_per_size_mm", numberObject(g.maxAbsPerSize)}};
}

QJsonObject optionsJson(const GradeRequest& r) {
  return {{"columns", qs(r.columns.empty() ? "size names" : r.columns)}, {"bodies", qs(r.bodies)},
          {"closed_loop", r.closedLoop}, {"threads", r.threads}};
}

// What a finished row depends on: the model and table files as they are now, and the options.
std::string fingerprint(const GradeRequest& r) {
  auto stamp = [](const std::string& path) {
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    const auto time = fs::last_write_time(path, ec).time_since_epoch().count();
    return QJsonObject{{"path", qs(fs::absolute(path).lexically_normal().string())},
                       {"bytes", double(size)}, {"mtime", double(time)}};
  };
  QJsonObject o{{"model", stamp(r.modelPath)}, {"table", stamp(r.tablePath)},
                {"columns", qs(r.columns)}, {"bodies", qs(r.bodies)}, {"closed_loop", r.closedLoop}};
  if (!r.columns.empty() && r.columns != "ansur") o["column_map"] = stamp(r.columns);
  return "# shapefactor grade " + QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString();
}

void checkRequest(GradeRequest& r) {
  if (r.bodies != "none" && r.bodies != "ply" && r.bodies != "obj" && r.bodies != "stl")
    throwBadUsage("--bodies takes none, ply, obj or stl, not '" + r.bodies + "'");
  if (r.threads < 0) throwBadUsage("--threads needs a positive number");
  if (r.threads == 0) r.threads = int(std::max(1u, std::thread::hardware_concurrency()));
  std::error_code ec;
  fs::create_directories(r.outDir, ec);
  if (!fs::is_directory(r.outDir)) throwBadUsage("cannot create the output folder '" + r.outDir + "'");
  io::ensureNotSameFile(r.tablePath, r.outDir + "/grade.csv");
}

class Progress {
public:
  Progress(std::ostream& out, size_t total) : out_(out), total_(total), start_(Clock::now()) {}
  void rowDone(bool failed) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    failed_ += failed;
    const double t = seconds();
    if (done_ == total_ || t - lastPrint_ >= 1.0) {
      out_ << "grade: " << done_ << "/" << total_ << " rows, " << failed_ << " failed, " << formatFixed(t, 1)
           << " s\n" << std::flush;
      lastPrint_ = t;
    }
  }
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

private:
  std::ostream& out_;
  size_t total_, done_ = 0, failed_ = 0;
  Clock::time_point start_;
  double lastPrint_ = 0;
  std::mutex mutex_;
};

// Runs work(i) for i in [0, count) on `threads` threads; the first exception
// stops the others and is rethrown.
template <class Work>
void forEachParallel(size_t count, int threads, Work work) {
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::mutex failureMutex;
  auto worker = [&] {
    try {
      for (size_t i = next++; i < count && !stop; i = next++) work(i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(failureMutex);
      if (!failure) failure = std::current_exception();
      stop = true;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads && size_t(t) < count; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

std::string bodyPath(const GradeRequest& request, const std::string& id) {
  return request.outDir + "/" + id + ".body." + request.bodies;
}

GradeSummary runGrade(const GradeRequest& requestIn, std::ostream& progressOut) {
  GradeRequest request = requestIn;
  checkRequest(request);
  const Clock::time_point start = Clock::now();
  const shapefactor::Model model = shapefactor::readModel(request.modelPath);
  const ColumnMap columns = request.columns.empty() ? ColumnMap() : ColumnMap::fromSpec(request.columns);
  const SizeChart chart = readSizeChart(request.tablePath, columns, model.sizes(), plausibleRanges(model));
  const std::vector<std::string>& sizes = model.sizes();

  GradeJournal journal(request.outDir + "/.grade-state", fingerprint(request), sizes, request.force);
  std::vector<GradeRow> rows(chart.rows.size());
  std::vector<size_t> todo;
  const bool bodies = request.bodies != "none";
  for (size_t i = 0; i < chart.rows.size(); ++i) {
    const GradeRow* done = journal.finished(chart.rows[i].id);
    if (done && (!bodies || !done->graded || fs::exists(bodyPath(request, done->id)))) rows[i] = *done;
    else todo.push_back(i);
  }
  const int resumed = int(chart.rows.size() - todo.size());
  if (resumed > 0) progressOut << "grade: " << resumed << " rows finished by an earlier run (--force regrades them)\n";

  const Grader grader(model, GradeOptions{request.closedLoop});
  Progress progress(progressOut, todo.size());
  forEachParallel(todo.size(), request.threads, [&](size_t t) {
    shapefactor::MorphedBody body;
    GradeRow row = grader.grade(chart.rows[todo[t]], body);
    if (row.graded && bodies) {
      try {
        shapefactor::writeMorphFile(bodyPath(request, row.id), model, body);
      } catch (const Error& e) {
        row.status = "body not written: " + e.reason();
      }
    }
    journal.append(row);
    progress.rowDone(!row.graded);
    rows[todo[t]] = std::move(row);
  });

  std::string csv = gradeCsvHeader(sizes);
  for (const GradeRow& row : rows) csv += gradeCsvLine(row, sizes);
  io::writeTextAtomically(request.outDir + "/grade.csv", csv);

  GradeSummary summary = summarise(rows);
  summary.resumed = resumed;
  summary.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  QJsonObject columnOf, failures;
  for (const auto& [size, column] : chart.columnOf) columnOf[qs(size)] = qs(column);
  for (const auto& [kind, count] : summary.failureReasons) failures[qs(kind)] = count;
  const QJsonObject root{
      {"model", qs(request.modelPath)}, {"table", qs(request.tablePath)}, {"options", optionsJson(request)},
      {"id_column", qs(chart.idColumn)}, {"columns", columnOf},
      {"ignored_columns", stringArray(chart.ignoredColumns)},
      {"predicted_sizes", stringArray(chart.missingSizes)},
      {"rows", summary.rows}, {"graded", summary.graded}, {"failed", summary.failed},
      {"flagged", summary.flagged}, {"rows_in_range", summary.inRange}, {"resumed", summary.resumed},
      {"failure_reasons", failures},
      {"gap_in_range", gapJson(summary.gapInRange)}, {"gap_out_of_range", gapJson(summary.gapOutOfRange)},
      {"seconds", summary.seconds}};
  io::writeTextAtomically(request.outDir + "/grade.json",
                          QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString());
  return summary;
}

}  // namespace sf::grading
