// Loads the real test plugins built into ${SF_BINARY_DIR}/test-plugins/.
#include "core/Error.h"
#include "pipeline/Pipeline.h"
#include "pipeline/PluginManager.h"

#include <gtest/gtest.h>
#include <cstdlib>

namespace sf {
namespace {

std::string pluginDir(const std::string& name) {
  return std::string(SF_BINARY_DIR) + "/test-plugins/" + name;
}

const PluginReport::Entry* entryFor(const PluginReport& report, const std::string& fileName) {
  for (const auto& entry : report.entries)
    if (entry.file.size() >= fileName.size() &&
        entry.file.compare(entry.file.size() - fileName.size(), fileName.size(), fileName) == 0)
      return &entry;
  return nullptr;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

BodyState twoPointScan() {
  BodyState state;
  state.scan.points = {Vec3(1, 2, 3), Vec3(-4, 5, 600)};
  return state;
}

TEST(PluginManager, LoadsTheExamplePluginAndItsStepMovesPoints) {
  StepRegistry registry;
  const PluginReport report = PluginManager::load({pluginDir("good")}, registry);
  ASSERT_EQ(report.searched.size(), 1u);
  const auto* entry = entryFor(report, "/example_translate.so");
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry->status, "loaded") << entry->reason;
  EXPECT_EQ(entry->pluginId, "example.translate");
  EXPECT_EQ(entry->version, "1.0.0");
  EXPECT_EQ(entry->stepIds, std::vector<std::string>{"example.translate"});

  const Step& step = registry.get("example.translate");
  EXPECT_EQ(step.info().kind, "align");
  BodyState state = twoPointScan();
  ParameterSet params;
  params.set("offset_mm", 12.5);
  params.set("axis", std::string("y"));
  step.run(state, params);
  EXPECT_FLOAT_EQ(state.scan.points[0].y(), 14.5f);
  EXPECT_FLOAT_EQ(state.scan.points[1].y(), 17.5f);
  EXPECT_FLOAT_EQ(state.scan.points[1].z(), 600.0f);
  EXPECT_EQ(state.timingsMs.count("example.translate"), 1u);
}

TEST(PluginManager, PluginStepRunsInsideThePipelineAndValidatesParameters) {
  StepRegistry registry;
  PluginManager::load({pluginDir("good")}, registry);
  Pipeline pipeline(registry);
  ParameterSet params;
  params.set("offset_mm", -100.0);  // default axis: z
  pipeline.setParameters("example.translate", params);
  BodyState state = twoPointScan();
  pipeline.run(state, "align", "align");
  EXPECT_FLOAT_EQ(state.scan.points[1].z(), 500.0f);

  params.set("offset_mm", 20000.0);
  pipeline.setParameters("example.translate", params);
  EXPECT_THROW(pipeline.run(state, "align", "align"), Error);
  BodyState empty;
  EXPECT_THROW(registry.get("example.translate").run(empty, {}), Error);
}

TEST(PluginManager, ReportsBrokenFilesAndKeepsGoing) {
  StepRegistry registry;
  const PluginReport report = PluginManager::load({pluginDir("broken"), pluginDir("good")}, registry);
  EXPECT_TRUE(registry.contains("example.translate"));

  const auto* notPlugin = entryFor(report, "/not_a_plugin.so");
  ASSERT_NE(notPlugin, nullptr);
  EXPECT_EQ(notPlugin->status, "broken");
  EXPECT_TRUE(contains(notPlugin->reason, "not a Qt plugin")) << notPlugin->reason;

  const auto* oldIid = entryFor(report, "/wrong_iid_plugin.so");
  ASSERT_NE(oldIid, nullptr);
  EXPECT_EQ(oldIid->status, "incompatible");
  EXPECT_TRUE(contains(oldIid->reason,
                       "incompatible: built for interface 0.9, this ShapeFactor needs 1.0"))
      << oldIid->reason;

  const auto* missing = entryFor(report, "/missing_symbol_plugin.so");
  ASSERT_NE(missing, nullptr);
  EXPECT_EQ(missing->status, "broken");
  EXPECT_TRUE(contains(missing->reason, "sf_test_symbol_defined_nowhere")) << missing->reason;

  const auto* badMeta = entryFor(report, "/bad_metadata_plugin.so");
  ASSERT_NE(badMeta, nullptr);
  EXPECT_EQ(badMeta->status, "broken");
  EXPECT_TRUE(contains(badMeta->reason, "'kind'")) << badMeta->reason;

  EXPECT_EQ(report.count("loaded"), 1u);
  EXPECT_EQ(registry.size(), 1u);
}

TEST(PluginManager, KeepsOneOfTwoCopiesAndReportsTheOther) {
  StepRegistry registry;
  const PluginReport report = PluginManager::load({pluginDir("dup")}, registry);
  const auto* first = entryFor(report, "/example_translate_dup_a.so");
  const auto* second = entryFor(report, "/example_translate_dup_b.so");
  ASSERT_NE(first, nullptr);
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(first->status, "loaded");
  EXPECT_EQ(second->status, "duplicate");
  EXPECT_TRUE(contains(second->reason, "example_translate_dup_a.so")) << second->reason;
  EXPECT_EQ(registry.size(), 1u);
  EXPECT_EQ(registry.originOf("example.translate"), first->file);
}

TEST(PluginManager, EarlierDirectoryWinsOverLaterOnes) {
  StepRegistry registry;
  const PluginReport report = PluginManager::load({pluginDir("good"), pluginDir("dup")}, registry);
  EXPECT_EQ(report.count("loaded"), 1u);
  EXPECT_EQ(report.count("duplicate"), 2u);
  EXPECT_EQ(registry.originOf("example.translate"), pluginDir("good") + "/example_translate.so");
}

TEST(PluginManager, MissingDirectoryIsListedNotFatal) {
  StepRegistry registry;
  const PluginReport report = PluginManager::load({"/nonexistent/sf-plugins"}, registry);
  EXPECT_EQ(report.searched, std::vector<std::string>{"/nonexistent/sf-plugins"});
  EXPECT_TRUE(report.entries.empty());
}

TEST(PluginManager, DefaultSearchPathStartsWithTheEnvironment) {
  setenv("SHAPEFACTOR_PLUGIN_PATH", "/tmp/sf-a:/tmp/sf-b::/tmp/sf-a", 1);
  const auto paths = PluginManager::defaultSearchPaths();
  unsetenv("SHAPEFACTOR_PLUGIN_PATH");
  ASSERT_GE(paths.size(), 3u);
  EXPECT_EQ(paths[0], "/tmp/sf-a");
  EXPECT_EQ(paths[1], "/tmp/sf-b");
  EXPECT_TRUE(contains(paths[2], "lib/shapefactor/plugins")) << paths[2];
  EXPECT_FALSE(contains(paths[2], "..")) << "paths are cleaned: " << paths[2];
  EXPECT_TRUE(contains(paths.back(), "lib/shapefactor/plugins")) << paths.back();
}

}  // namespace
}  // namespace sf
