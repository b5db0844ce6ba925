// `shapefactor help [command]`.
#include "CommandTable.h"
#include "core/Error.h"

#include <algorithm>
#include <ostream>

namespace sf::cli {

void printOverview(std::ostream& out) {
  out << "usage: shapefactor <command> [options]\n"
         "       shapefactor --version | --help | help <command>\n\n"
         "Personalised 3D body models from scans: shape factors for garment CAD.\n"
         "All lengths in mm. Exit codes: 0 ok, 2 bad usage, 3 bad input data, 1 other.\n\n"
         "Commands:\n";
  size_t width = 0;
  for (const auto& command : commandTable()) width = std::max(width, command->name().size());
  for (const auto& command : commandTable())
    out << "  " << command->name() << std::string(width + 2 - command->name().size(), ' ')
        << command->summary() << "\n";
  out << "\nRun 'shapefactor help <command>' for a command's options.\n";
}

void printCommandHelp(const Command& command, std::ostream& out) {
  out << "shapefactor " << command.name() << ": " << command.summary() << "\n\n"
      << command.help();
}

namespace {

class HelpCommand : public Command {
public:
  std::string name() const override { return "help"; }
  std::string summary() const override { return "show the commands, or one command's options"; }
  std::string help() const override {
    return "usage: shapefactor help [command]\n";
  }
  int run(CommandContext& context) const override {
    const std::vector<std::string> names = context.args().positionals();
    context.args().finish();
    if (names.empty()) {
      printOverview(context.out());
      return 0;
    }
    if (names.size() > 1) throwBadUsage("help: give one command name");
    const Command* command = findCommand(names.front());
    if (!command)
      throwBadUsage("unknown command '" + names.front() + "'", "see shapefactor --help");
    printCommandHelp(*command, context.out());
    return 0;
  }
};

}  // namespace

std::unique_ptr<Command> makeHelpCommand() { return std::make_unique<HelpCommand>(); }

}  // namespace sf::cli
