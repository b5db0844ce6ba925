#pragma once
// A valid-looking plugin whose library cannot be loaded (undefined symbol).
#include "pipeline/StepPlugin.h"
#include <QObject>

class MissingSymbolPlugin : public QObject, public sf::StepPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID SF_STEP_PLUGIN_IID FILE "missing_symbol.json")
  Q_INTERFACES(sf::StepPlugin)

public:
  std::vector<std::shared_ptr<const sf::Step>> steps() const override;
};
