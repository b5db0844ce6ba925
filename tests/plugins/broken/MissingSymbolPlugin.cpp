#include "MissingSymbolPlugin.h"

// Defined nowhere: a data symbol is resolved when the library is opened, so
// dlopen fails with "undefined symbol" even with lazy binding.
extern int sf_test_symbol_defined_nowhere;

std::vector<std::shared_ptr<const sf::Step>> MissingSymbolPlugin::steps() const {
  std::vector<std::shared_ptr<const sf::Step>> none;
  none.reserve(static_cast<size_t>(sf_test_symbol_defined_nowhere));  // really used
  return none;
}
