#pragma once
// The clean step as a Qt plugin (info.json carries its metadata).
#include "pipeline/StepPlugin.h"
#include <QObject>

namespace sf::plugins {

class CleanPlugin : public QObject, public StepPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID SF_STEP_PLUGIN_IID FILE "info.json")
  Q_INTERFACES(sf::StepPlugin)

public:
  std::vector<std::shared_ptr<const Step>> steps() const override;
};

}  // namespace sf::plugins
