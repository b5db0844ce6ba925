#pragma once
// Right interface, but info.json has no "kind": refused before it is loaded.
#include "pipeline/StepPlugin.h"
#include <QObject>

class BadMetadataPlugin : public QObject, public sf::StepPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID SF_STEP_PLUGIN_IID FILE "bad_metadata.json")
  Q_INTERFACES(sf::StepPlugin)

public:
  std::vector<std::shared_ptr<const sf::Step>> steps() const override { return {}; }
};
