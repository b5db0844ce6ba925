// libFuzzer harness: project::parseProject() on arbitrary bytes, checked
// against steps of every pipeline kind with one parameter of each type (the
// project unit tests' SchemaStep). sf::Error is the expected answer to bad
// input; anything else (other exceptions, sanitizer reports, leaks) is a bug.
// A project that parses must also write and parse back to the same content.
#include "ProjectTestSteps.h"
#include "core/Error.h"
#include "project/ProjectJson.h"
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

namespace {

bool sameContent(const sf::project::StudioProject& a, const sf::project::StudioProject& b) {
  if (a.scans.size() != b.scans.size() || a.steps != b.steps || a.current != b.current ||
      a.parameters.size() != b.parameters.size())
    return false;
  for (size_t i = 0; i < a.scans.size(); ++i)
    if (a.scans[i].path != b.scans[i].path || a.scans[i].manualLandmarks != b.scans[i].manualLandmarks)
      return false;
  for (const auto& [id, set] : a.parameters)
    if (!b.parameters.count(id) || b.parameters.at(id).values() != set.values()) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const sf::StepRegistry registry = sf::test::schemaStepRegistry();
  const std::string_view json(reinterpret_cast<const char*>(data), size);
  sf::project::StudioProject project;
  try {
    project = sf::project::parseProject(json, "fuzz.sfproj", registry);
  } catch (const sf::Error&) {
    return 0;
  }
  // What was accepted must survive a save and a load unchanged.
  const sf::project::StudioProject back =
      sf::project::parseProject(sf::project::projectToJson(project), "saved.sfproj", registry);
  if (!sameContent(project, back)) std::abort();
  return 0;
}
