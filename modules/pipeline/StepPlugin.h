#pragma once
// The Qt plugin interface every step plugin implements. The IID carries the
// interface version: a plugin built against another major version is refused
// with a clear report instead of being loaded.
#include "pipeline/Step.h"
#include <QtPlugin>
#include <memory>
#include <vector>

#define SF_STEP_PLUGIN_IID "org.shapefactor.StepPlugin/1.0"

namespace sf {

class StepPlugin {
public:
  virtual ~StepPlugin() = default;
  // The steps this plugin offers (usually one). Called once after loading.
  virtual std::vector<std::shared_ptr<const Step>> steps() const = 0;
};

}  // namespace sf

Q_DECLARE_INTERFACE(sf::StepPlugin, SF_STEP_PLUGIN_IID)
