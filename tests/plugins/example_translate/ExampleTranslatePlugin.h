#pragma once
// The Qt side of the example: a QObject that implements sf::StepPlugin and
// carries info.json as its metadata. This is all a plugin needs besides steps.
#include "pipeline/StepPlugin.h"
#include <QObject>

namespace sf::example {

class ExampleTranslatePlugin : public QObject, public StepPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID SF_STEP_PLUGIN_IID FILE "info.json")
  Q_INTERFACES(sf::StepPlugin)

public:
  std::vector<std::shared_ptr<const Step>> steps() const override;
};

}  // namespace sf::example
