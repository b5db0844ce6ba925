#pragma once
// The steps available to a pipeline, by id. Built-in steps and plugins
// register here; the first registration of an id wins, later ones are recorded
// as duplicates so the user sees why a plugin's step is not used.
#include "pipeline/Step.h"
#include <memory>
#include <string>
#include <vector>

namespace sf {

class StepRegistry {
public:
  struct Duplicate {
    std::string stepId;
    std::string keptOrigin;     // where the registered step came from
    std::string droppedOrigin;  // where the refused one came from
  };

  // Registers the step under info().id. Returns false (and records a Duplicate)
  // when the id is taken. Throws sf::Error (BadUsage) for a null step, an empty
  // id or a kind that is not one of pipelineKinds().
  bool add(std::shared_ptr<const Step> step, const std::string& origin = "built-in");

  const Step* find(const std::string& id) const;  // nullptr when unknown
  const Step& get(const std::string& id) const;   // throws sf::Error (BadUsage)
  bool contains(const std::string& id) const { return find(id) != nullptr; }
  std::string originOf(const std::string& id) const;  // "" when unknown

  std::vector<const Step*> all() const;  // registration order
  std::vector<const Step*> ofKind(const std::string& kind) const;  // registration order
  const std::vector<Duplicate>& duplicates() const { return duplicates_; }
  size_t size() const { return entries_.size(); }

private:
  struct Entry {
    std::shared_ptr<const Step> step;
    StepInfo info;
    std::string origin;
  };
  const Entry* findEntry(const std::string& id) const;

  std::vector<Entry> entries_;
  std::vector<Duplicate> duplicates_;
};

}  // namespace sf
