#pragma once
// Small in-test steps: they record that they ran and can be told to fail.
#include "core/Error.h"
#include "pipeline/Step.h"
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

namespace sf::test {

class FakeStep : public Step {
public:
  enum class Failure { None, SfError, StdException, MissingInput };

  FakeStep(std::string id, std::string kind, Failure failure = Failure::None, int sleepMs = 0)
      : id_(std::move(id)), kind_(std::move(kind)), failure_(failure), sleepMs_(sleepMs) {}

  StepInfo info() const override { return {id_, kind_, "Fake " + id_, "for tests", "1.0"}; }
  ParameterSchema parameters() const override {
    ParameterSpec gain;
    gain.name = "gain";
    gain.type = ParameterType::Int;
    gain.defaultValue = 1;
    gain.minimum = 0;
    gain.maximum = 10;
    return {gain};
  }

protected:
  void checkInputs(const BodyState&) const override {
    if (failure_ == Failure::MissingInput) throwBadUsage("needs landmarks");
  }
  void execute(BodyState& state, const ParameterSet& params) const override {
    if (sleepMs_ > 0) std::this_thread::sleep_for(std::chrono::milliseconds(sleepMs_));
    if (failure_ == Failure::SfError) throwBadInput("scan.ply", "no points above the floor");
    if (failure_ == Failure::StdException) throw std::runtime_error("vector too long");
    state.warnings.push_back(id_ + " gain=" + std::to_string(params.getInt(parameters(), "gain")));
  }

private:
  std::string id_, kind_;
  Failure failure_;
  int sleepMs_;
};

inline std::shared_ptr<const Step> fakeStep(const std::string& id, const std::string& kind,
                                            FakeStep::Failure failure = FakeStep::Failure::None) {
  return std::make_shared<FakeStep>(id, kind, failure);
}

}  // namespace sf::test
