// Runs the built `shapefactor` binary as a user would.
#include "CliRunner.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

using Result = sf::test::CliResult;

Result runCli(const QStringList& args, const QString& pluginPath = {}) {
  const Result r = sf::test::runCli(args, pluginPath, 30000);
  EXPECT_FALSE(r.crashed) << "shapefactor crashed or hung";
  return r;
}

QString testPlugins(const char* name) {
  return QString(SF_BINARY_DIR) + "/test-plugins/" + name;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

int lineCount(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(Cli, VersionPrintsTheProjectVersion) {
  const Result r = runCli({"--version"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.out, "shapefactor 0.1.0\n");
}

TEST(Cli, HelpListsSubcommands) {
  const Result r = runCli({"--help"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_TRUE(has(r.out, "usage: shapefactor")) << r.out;
  EXPECT_TRUE(has(r.out, "  plugins ")) << r.out;
  EXPECT_TRUE(has(r.out, "  help ")) << r.out;
}

TEST(Cli, CommandHelpBothWays) {
  const Result viaHelp = runCli({"help", "plugins"});
  const Result viaFlag = runCli({"plugins", "--help"});
  EXPECT_EQ(viaHelp.exitCode, 0);
  EXPECT_EQ(viaFlag.exitCode, 0);
  EXPECT_TRUE(has(viaHelp.out, "usage: shapefactor plugins [--json]")) << viaHelp.out;
  EXPECT_EQ(viaHelp.out, viaFlag.out);
}

TEST(Cli, UnknownCommandOrFlagIsOneLineAndExit2) {
  for (const QStringList& args : {QStringList{"frobnicate"}, QStringList{"--frobnicate"},
                                  QStringList{"plugins", "--frobnicate"},
                                  QStringList{"help", "frobnicate"}}) {
    const Result r = runCli(args);
    EXPECT_EQ(r.exitCode, 2) << args.join(' ').toStdString();
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_TRUE(has(r.err, "shapefactor: ")) << r.err;
    EXPECT_TRUE(has(r.err, "frobnicate")) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

// The split fit (docs/scale.md): options are checked before any work, and a
// file that is not a shard is bad input naming it.
TEST(Cli, SplitFitUsageAndShardErrors) {
  const std::string dir = std::filesystem::temp_directory_path() / ("sf-cli-split-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string notShard = dir + "/notes.acc";
  std::ofstream(notShard) << "not a shard\n";
  const QString model = QString::fromStdString(dir + "/model.ply");
  const QString shard = QString::fromStdString(notShard);
  for (const QStringList& args : {QStringList{"fit", "--merge", shard, "--sizes", "bust", "--out", model},
                                  QStringList{"fit", "--merge", shard},
                                  QStringList{"fit", shard, "--sizes", "bust", "--out", model, "--partial", shard}}) {
    const Result r = runCli(args);
    EXPECT_EQ(r.exitCode, 2) << args.join(' ').toStdString() << "\n" << r.err;
  }
  const Result r = runCli({"fit", "--merge", shard, "--out", model});
  EXPECT_EQ(r.exitCode, 3) << r.err;
  EXPECT_TRUE(has(r.err, "notes.acc") && has(r.err, "not a ShapeFactor fit shard")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/model.ply"));
  std::filesystem::remove_all(dir);
}

// VTK and the GUI libraries took ~100 ms to load on every start; only
// `render` needs them and opens them itself. The dynamic loader's own log
// (LD_DEBUG) lists every library the process maps.
TEST(Cli, StartsWithoutVtkOrGuiLibraries) {
  qputenv("LD_DEBUG", "files");
  const Result r = runCli({"plugins"});  // loads every step plugin, as process does
  qunsetenv("LD_DEBUG");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_TRUE(has(r.err, "libQt6Core")) << "no loader log: " << r.err.substr(0, 300);
  // (OpenCV's core, used by the landmark step, brings libGLX and libX11 along.)
  for (const char* gui : {"libvtk", "libQt6Gui", "libQt6Widgets", "libQt6OpenGL"})
    EXPECT_FALSE(has(r.err, gui)) << gui << " is loaded at start-up";
}

TEST(Cli, NoArgumentsIsAUsageError) {
  const Result r = runCli({});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(has(r.err, "usage: shapefactor")) << r.err;
}

TEST(Cli, PluginsListsTheExampleStepAndItsParameters) {
  const Result r = runCli({"plugins"}, testPlugins("good"));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, testPlugins("good").toStdString())) << r.out;
  EXPECT_TRUE(has(r.out, "step example.translate  [align]")) << r.out;
  EXPECT_TRUE(has(r.out, "--example.translate.offset_mm=<double>  default 0  range [-10000, "
                         "10000]  unit mm")) << r.out;
  EXPECT_TRUE(has(r.out, "--example.translate.axis=<choice>  default z  one of x|y|z")) << r.out;
  EXPECT_TRUE(has(r.out, "Problems: 0")) << r.out;
}

TEST(Cli, PluginsJsonHasStepsAndProblems) {
  const Result r = runCli({"plugins", "--json"},
                          testPlugins("good") + ":" + testPlugins("broken"));
  EXPECT_EQ(r.exitCode, 0) << r.err;  // broken plugins are reported, not fatal
  EXPECT_TRUE(has(r.out, "\"id\": \"example.translate\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"name\": \"offset_mm\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"unit\": \"mm\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"status\": \"incompatible\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"status\": \"broken\"")) << r.out;
}

TEST(Cli, PluginsTextListsProblemsWithReasons) {
  const Result r = runCli({"plugins"}, testPlugins("broken") + ":" + testPlugins("dup"));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "incompatible: ")) << r.out;
  EXPECT_TRUE(has(r.out, "built for interface 0.9, this ShapeFactor needs 1.0")) << r.out;
  EXPECT_TRUE(has(r.out, "duplicate: ")) << r.out;
  EXPECT_TRUE(has(r.out, "broken: ")) << r.out;
}

}  // namespace
