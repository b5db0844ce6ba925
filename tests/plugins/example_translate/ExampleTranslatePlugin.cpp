#include "ExampleTranslatePlugin.h"

#include "TranslateStep.h"

namespace sf::example {

std::vector<std::shared_ptr<const Step>> ExampleTranslatePlugin::steps() const {
  return {std::make_shared<TranslateStep>()};
}

}  // namespace sf::example
