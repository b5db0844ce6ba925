#include "CommandTable.h"

namespace sf::cli {

// Each subcommand's file defines its factory; adding one is a declaration here
// and a line in the table below.
std::unique_ptr<Command> makeHelpCommand();
std::unique_ptr<Command> makePluginsCommand();
std::unique_ptr<Command> makeProcessCommand();
std::unique_ptr<Command> makeRenderCommand();
std::unique_ptr<Command> makeDemoCommand();
std::unique_ptr<Command> makeMeasureCommand();
std::unique_ptr<Command> makeFitCommand(), makeMorphCommand(), makeEvaluateCommand();
std::unique_ptr<Command> makeGradeCommand();

const std::vector<std::unique_ptr<Command>>& commandTable() {
  static const std::vector<std::unique_ptr<Command>> table = [] {
    std::vector<std::unique_ptr<Command>> commands;
    commands.push_back(makeProcessCommand());
    commands.push_back(makeRenderCommand());
    commands.push_back(makeMeasureCommand());
    for (auto make : {makeFitCommand, makeMorphCommand, makeEvaluateCommand}) commands.push_back(make());
    commands.push_back(makeGradeCommand());
    commands.push_back(makeDemoCommand());
    commands.push_back(makePluginsCommand());
    commands.push_back(makeHelpCommand());
    return commands;
  }();
  return table;
}

const Command* findCommand(const std::string& name) {
  for (const auto& command : commandTable())
    if (command->name() == name) return command.get();
  return nullptr;
}

}  // namespace sf::cli
