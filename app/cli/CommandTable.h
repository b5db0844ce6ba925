#pragma once
// The list of subcommands, in the order `shapefactor --help` shows them.
#include "Command.h"
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace sf::cli {

const std::vector<std::unique_ptr<Command>>& commandTable();
const Command* findCommand(const std::string& name);  // nullptr when unknown

// `shapefactor --help`: usage and one line per subcommand.
void printOverview(std::ostream& out);
// `shapefactor help <name>` and `shapefactor <name> --help`.
void printCommandHelp(const Command& command, std::ostream& out);

}  // namespace sf::cli
