#pragma once
// Runs pipeline steps on scans off the GUI thread (QtConcurrent), one scan
// after the other, reporting progress and allowing a cancel between steps.
// Each job works on a copy of the scan and of the pipeline configuration, so
// the user may keep editing while it runs; the result replaces the scan's
// state on the GUI thread.
#include "ScanEntry.h"
#include "pipeline/Pipeline.h"
#include <QFutureWatcher>
#include <functional>
#include <QObject>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

namespace sf::studio {

class StudioSession;

class PipelineRunner : public QObject {
  Q_OBJECT
public:
  explicit PipelineRunner(StudioSession& session, QObject* parent = nullptr);
  ~PipelineRunner() override;

  bool busy() const { return busy_; }
  // Runs kinds from..to (empty = first/last) on the given scans. Ignored while busy.
  void start(const std::vector<int>& scans, const std::string& from = {},
             const std::string& to = {});
  void cancel() { cancelRequested_ = true; }
  // Processes events until the run is over (scripted start, tests).
  bool waitForFinished(int timeoutMs = 600000);

  struct JobResult {
    ScanEntry entry;
    std::vector<std::string> completed;  // kinds that ran in this job
    QString error;
    bool cancelled = false;
  };
  // The job itself, callable without threads (tests, batch).
  static JobResult runJob(const Pipeline& pipeline, ScanEntry entry,
                          const std::vector<std::string>& kinds,
                          const std::function<bool(const std::string&, int, int)>& progress);

signals:
  // position: 0-based among the scans of this run.
  void progress(int position, int scanCount, QString kind, int stepIndex, int stepCount);
  void scanFinished(int scanIndex, bool ok, QString message);
  void finished(bool cancelled);

private:
  void startNext();
  void onJobDone();

  StudioSession& session_;
  QFutureWatcher<JobResult> watcher_;
  std::vector<int> queue_;
  size_t position_ = 0;
  std::vector<std::string> kinds_;
  std::atomic<bool> cancelRequested_{false};
  bool busy_ = false;
  bool cancelled_ = false;
};

}  // namespace sf::studio
