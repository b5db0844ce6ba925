// `shapefactor`: global flags, then dispatch to a subcommand of CommandTable.
// Errors become one line on stderr and the exit code of their kind.
#include "CommandTable.h"
#include "core/Error.h"
#include "core/HeapReuse.h"

#include <QCoreApplication>
#include <iostream>

namespace {

using sf::cli::Command;

bool isHelpFlag(const std::string& arg) { return arg == "--help" || arg == "-h"; }

int usageError(const std::string& message) {
  std::cerr << "shapefactor: " << message << " (see shapefactor --help)\n";
  return 2;
}

int runCommand(const Command& command, std::vector<std::string> args) {
  for (const std::string& arg : args)
    if (isHelpFlag(arg)) {
      sf::cli::printCommandHelp(command, std::cout);
      return 0;
    }
  try {
    sf::cli::CommandContext context({std::move(args), command.name()}, std::cout, std::cerr);
    return command.run(context);
  } catch (const sf::Error& error) {
    std::cerr << "shapefactor: " << error.message() << "\n";
    return error.exitCode();
  } catch (const std::exception& error) {
    std::cerr << "shapefactor: internal error: " << error.what() << "\n";
    return 1;
  }
}

int dispatch(const std::vector<std::string>& args) {
  if (args.empty()) {
    sf::cli::printOverview(std::cerr);
    return 2;
  }
  const std::string& first = args.front();
  if (first == "--version") {
    std::cout << "shapefactor " << SF_VERSION << "\n";
    return 0;
  }
  if (isHelpFlag(first)) {
    sf::cli::printOverview(std::cout);
    return 0;
  }
  if (first.rfind("-", 0) == 0) return usageError("unknown option '" + first + "'");
  const Command* command = sf::cli::findCommand(first);
  if (!command) return usageError("unknown command '" + first + "'");
  return runCommand(*command, {args.begin() + 1, args.end()});
}

}  // namespace

int main(int argc, char** argv) {
  // QCoreApplication gives QPluginLoader and applicationDirPath() what they need.
  QCoreApplication app(argc, argv);
  sf::keepFreedHeapForReuse();  // the pipeline's steps allocate and free large buffers
  return dispatch({argv + 1, argv + argc});
}
