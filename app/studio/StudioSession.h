#pragma once
// The studio's document: the loaded step plugins, the pipeline configuration
// (chosen step per kind, parameters) and the population of scans. No widgets;
// the main window, the project file and the tests all work through it.
#include "ScanEntry.h"
#include "pipeline/Pipeline.h"
#include "pipeline/PluginReport.h"
#include "pipeline/StepRegistry.h"
#include <QObject>
#include <QStringList>
#include <memory>
#include <vector>

namespace sf::studio {

class StudioSession : public QObject {
  Q_OBJECT
public:
  // Loads the default plugin directories (PluginManager::loadDefault).
  explicit StudioSession(QObject* parent = nullptr);

  const StepRegistry& registry() const { return registry_; }
  const PluginReport& pluginReport() const { return pluginReport_; }
  Pipeline& pipeline() { return pipeline_; }
  const Pipeline& pipeline() const { return pipeline_; }
  // Steps registered for a kind, in registration order.
  std::vector<const Step*> stepsOfKind(const std::string& kind) const;
  // The step id used for `kind`; "" when no plugin offers it.
  std::string chosenStep(const std::string& kind) const;
  void chooseStep(const std::string& kind, const std::string& stepId);
  void setParameters(const std::string& stepId, const ParameterSet& params);

  int scanCount() const { return int(scans_.size()); }
  ScanEntry& scan(int index) { return *scans_.at(size_t(index)); }
  const ScanEntry& scan(int index) const { return *scans_.at(size_t(index)); }
  // Adds the files not already present; returns the index of the first one
  // given (present or new), -1 if none was usable. Unsupported files are
  // skipped and reported through `rejected`.
  int addScans(const QStringList& paths, QStringList* rejected = nullptr);
  void removeAllScans();
  int currentIndex() const { return current_; }
  ScanEntry* currentScan();
  const ScanEntry* currentScan() const;
  void setCurrentIndex(int index);

  // Records a manual landmark position for a scan (body frame) and applies it.
  // Neither this nor restoreLandmark announces the change: the caller does
  // (notifyScanUpdated), or the rerun it starts does when it ends.
  void setManualLandmark(int scanIndex, const std::string& name, const Vec3& position);
  // Puts back a landmark as it was before an edit (undo): `previous` is the
  // whole record; `wasManual` says whether it was a manual edit already.
  void restoreLandmark(int scanIndex, const std::string& name, const Landmark& previous,
                       bool wasManual);

  // Called when a scan's state has changed (the runner: replaced).
  void notifyScanUpdated(int index) { emit scanUpdated(index); }

signals:
  void scansChanged();
  void currentChanged(int index);
  void scanUpdated(int index);
  void configurationChanged();

private:
  StepRegistry registry_;
  PluginReport pluginReport_;
  Pipeline pipeline_;
  std::vector<std::unique_ptr<ScanEntry>> scans_;
  int current_ = -1;
};

}  // namespace sf::studio
