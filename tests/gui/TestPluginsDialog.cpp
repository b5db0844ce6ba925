// Help > Plugins: loaded plugins with their steps, refused ones with the reason.
#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "PluginsDialog.h"
#include "StudioSession.h"

#include <QLabel>
#include <QTableWidget>
#include <gtest/gtest.h>

using namespace sf;
using namespace sf::studio;

namespace {

PluginReport sampleReport() {
  PluginReport report;
  report.searched = {"/opt/sf/plugins", "/missing/dir"};
  PluginReport::Entry good;
  good.file = "/opt/sf/plugins/libsf_align.so";
  good.status = "loaded";
  good.stepIds = {"align"};
  good.pluginId = "align";
  good.version = "1.0";
  PluginReport::Entry bad;
  bad.file = "/opt/sf/plugins/libold.so";
  bad.status = "incompatible";
  bad.reason = "plugin API version 1, this build needs 2";
  report.entries = {good, bad};
  return report;
}

}  // namespace

TEST(PluginsDialog, ListsLoadedStepsAndWhyOthersFailed) {
  test::ensureApplication();
  PluginsDialog dialog(sampleReport());
  QTableWidget* table = dialog.table();
  ASSERT_EQ(table->rowCount(), 2);
  EXPECT_EQ(table->item(0, 0)->text(), "libsf_align.so");
  EXPECT_EQ(table->item(0, 3)->text(), "loaded");
  EXPECT_EQ(table->item(0, 4)->text(), "align");
  EXPECT_EQ(table->item(1, 3)->text(), "incompatible");
  EXPECT_EQ(table->item(1, 4)->text(), "plugin API version 1, this build needs 2");
  const auto* summary = dialog.findChild<QLabel*>("pluginsSummary");
  ASSERT_NE(summary, nullptr);
  EXPECT_TRUE(summary->text().contains("1 loaded, 1 not loaded"));
  EXPECT_TRUE(summary->text().contains("/missing/dir"));
}

TEST(PluginsDialog, HelpMenuShowsTheSessionsPlugins) {
  test::ensureApplication();
  MainWindow window;
  window.setInteractive(false);
  PluginsDialog* dialog = window.showPluginsDialog();
  ASSERT_NE(dialog, nullptr);
  const PluginReport& report = window.session().pluginReport();
  EXPECT_EQ(dialog->table()->rowCount(), int(report.entries.size()));
  // The build's own step plugins are found and loaded.
  ASSERT_GT(report.count("loaded"), 0u);
  int loadedRows = 0;
  for (int row = 0; row < dialog->table()->rowCount(); ++row)
    loadedRows += dialog->table()->item(row, 3)->text() == "loaded";
  EXPECT_EQ(loadedRows, int(report.count("loaded")));
  dialog->close();
}
