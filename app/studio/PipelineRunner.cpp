#include "PipelineRunner.h"

#include "StudioSession.h"
#include "core/Error.h"
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>
#include <QtConcurrent/QtConcurrent>
#include <algorithm>

namespace sf::studio {
namespace {

// A run from `load` starts the body afresh; a later start needs the steps before it.
QString prepareState(ScanEntry& entry, const std::vector<std::string>& kinds) {
  const std::vector<std::string>& all = pipelineKinds();
  const auto first = std::find(all.begin(), all.end(), kinds.front());
  if (first == all.begin()) {
    entry.state = BodyState{};
    entry.state.name = entry.displayName().section('.', 0, 0).toStdString();
    entry.state.scan.sourcePath = entry.path.toStdString();
    entry.doneKinds.clear();
    return {};
  }
  const std::string& previous = *(first - 1);
  if (!entry.hasRun(previous))
    return QString("%1: run the '%2' step before '%3'")
        .arg(entry.displayName(), QString::fromStdString(previous),
             QString::fromStdString(kinds.front()));
  // Later results are stale once an earlier step reruns.
  entry.doneKinds.erase(std::find(entry.doneKinds.begin(), entry.doneKinds.end(), previous) + 1,
                        entry.doneKinds.end());
  return {};
}

}  // namespace

PipelineRunner::PipelineRunner(StudioSession& session, QObject* parent)
    : QObject(parent), session_(session) {
  connect(&watcher_, &QFutureWatcher<JobResult>::finished, this, &PipelineRunner::onJobDone);
}

PipelineRunner::~PipelineRunner() {
  cancelRequested_ = true;
  // Only a running job's future: a finished one's result was taken (onJobDone),
  // which resets it, and waiting on it would never return.
  if (busy_) watcher_.waitForFinished();
}

PipelineRunner::JobResult PipelineRunner::runJob(
    const Pipeline& pipeline, ScanEntry entry, const std::vector<std::string>& kinds,
    const std::function<bool(const std::string&, int, int)>& progress) {
  JobResult result;
  entry.forgetVertexFitError();  // the steps below change what it was computed from
  result.error = prepareState(entry, kinds);
  if (result.error.isEmpty()) {
    const int total = int(kinds.size());
    for (int i = 0; i < total; ++i) {
      const std::string& kind = kinds[size_t(i)];
      if (progress && !progress(kind, i, total)) {
        result.cancelled = true;
        break;
      }
      try {
        pipeline.run(entry.state, kind, kind);
      } catch (const Error& e) {
        result.error = QString::fromStdString(e.file().empty()
                                                  ? e.withFile(entry.path.toStdString()).message()
                                                  : e.message());
        break;
      } catch (const std::exception& e) {
        result.error = entry.path + ": " + e.what();
        break;
      }
      // Manual corrections win over the detector on every rerun.
      if (kind == "landmarks") applyManualLandmarks(entry);
      entry.doneKinds.push_back(kind);
      result.completed.push_back(kind);
    }
  }
  entry.lastError = result.error;
  result.entry = std::move(entry);
  return result;
}

void PipelineRunner::start(const std::vector<int>& scans, const std::string& from,
                           const std::string& to) {
  if (busy_ || scans.empty()) return;
  kinds_ = Pipeline::kindRange(from, to);
  queue_ = scans;
  position_ = 0;
  cancelRequested_ = false;
  cancelled_ = false;
  busy_ = true;
  startNext();
}

void PipelineRunner::startNext() {
  if (position_ >= queue_.size() || cancelled_) {
    busy_ = false;
    emit finished(cancelled_);
    return;
  }
  const int scanIndex = queue_[position_];
  const int position = int(position_), count = int(queue_.size());
  ScanEntry entry = session_.scan(scanIndex);
  const Pipeline pipeline = session_.pipeline();
  const std::vector<std::string> kinds = kinds_;
  auto progressFn = [this, position, count](const std::string& kind, int index, int total) {
    emit progress(position, count, QString::fromStdString(kind), index, total);
    return !cancelRequested_.load();
  };
  // The scan's state is copied once, here, and moved from then on (into the
  // job, out of the future): each copy of a dense scan's state costs a drop
  // milliseconds.
  auto job = [pipeline, entry = std::move(entry), kinds, progressFn]() mutable {
    return runJob(pipeline, std::move(entry), kinds, progressFn);
  };
  watcher_.setFuture(QtConcurrent::run(std::move(job)));
}

void PipelineRunner::onJobDone() {
  JobResult result = watcher_.future().takeResult();
  const int scanIndex = queue_[position_];
  ScanEntry& target = session_.scan(scanIndex);
  // Keep manual edits made while the job ran.
  auto manual = target.manualLandmarks;
  target = std::move(result.entry);
  target.manualLandmarks = manual;
  applyManualLandmarks(target);
  session_.notifyScanUpdated(scanIndex);
  cancelled_ = result.cancelled;
  const bool ok = result.error.isEmpty() && !result.cancelled;
  emit scanFinished(scanIndex, ok,
                    result.cancelled ? QString("%1: cancelled").arg(target.displayName())
                    : ok ? QString("%1: ran %2 step(s)")
                               .arg(target.displayName())
                               .arg(result.completed.size())
                         : result.error);
  ++position_;
  startNext();
}

bool PipelineRunner::waitForFinished(int timeoutMs) {
  QElapsedTimer timer;
  timer.start();
  while (busy_ && timer.elapsed() < timeoutMs)
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
  return !busy_;
}

}  // namespace sf::studio
