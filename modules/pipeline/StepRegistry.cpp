#include "pipeline/StepRegistry.h"

#include "core/Error.h"

#include <algorithm>

namespace sf {
namespace {

bool isPipelineKind(const std::string& kind) {
  const auto& kinds = pipelineKinds();
  return std::find(kinds.begin(), kinds.end(), kind) != kinds.end();
}

std::string kindList() {
  std::string list;
  for (const std::string& kind : pipelineKinds()) list += (list.empty() ? "" : ", ") + kind;
  return list;
}

}  // namespace

bool StepRegistry::add(std::shared_ptr<const Step> step, const std::string& origin) {
  if (!step) throwBadUsage("cannot register a null step (from " + origin + ")");
  StepInfo info = step->info();
  if (info.id.empty()) throwBadUsage("a step from " + origin + " has an empty id");
  if (!isPipelineKind(info.kind))
    throw Error(ErrorKind::BadUsage,
                "unknown kind '" + info.kind + "' (expected one of " + kindList() + ")", {},
                info.id);
  if (const Entry* existing = findEntry(info.id)) {
    duplicates_.push_back({info.id, existing->origin, origin});
    return false;
  }
  entries_.push_back({std::move(step), std::move(info), origin});
  return true;
}

const StepRegistry::Entry* StepRegistry::findEntry(const std::string& id) const {
  for (const Entry& entry : entries_)
    if (entry.info.id == id) return &entry;
  return nullptr;
}

const Step* StepRegistry::find(const std::string& id) const {
  const Entry* entry = findEntry(id);
  return entry ? entry->step.get() : nullptr;
}

const Step& StepRegistry::get(const std::string& id) const {
  if (const Step* step = find(id)) return *step;
  std::string known;
  for (const Entry& entry : entries_) known += (known.empty() ? "" : ", ") + entry.info.id;
  throwBadUsage("unknown step '" + id + "'",
                known.empty() ? "no steps are registered: check `shapefactor plugins`"
                              : "known steps: " + known);
}

std::string StepRegistry::originOf(const std::string& id) const {
  const Entry* entry = findEntry(id);
  return entry ? entry->origin : std::string();
}

std::vector<const Step*> StepRegistry::all() const {
  std::vector<const Step*> steps;
  for (const Entry& entry : entries_) steps.push_back(entry.step.get());
  return steps;
}

std::vector<const Step*> StepRegistry::ofKind(const std::string& kind) const {
  std::vector<const Step*> steps;
  for (const Entry& entry : entries_)
    if (entry.info.kind == kind) steps.push_back(entry.step.get());
  return steps;
}

}  // namespace sf
