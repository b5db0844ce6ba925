#include "CliRunner.h"
#include <QProcess>
#include <QProcessEnvironment>

namespace sf::test {

CliResult runCli(const QStringList& args, const QString& pluginPath, int timeoutMs) {
  QProcess process;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("SHAPEFACTOR_PLUGIN_PATH", pluginPath);
  process.setProcessEnvironment(env);
  process.start(SF_CLI_PATH, args);
  CliResult r;
  if (!process.waitForFinished(timeoutMs)) {
    process.kill();
    process.waitForFinished();
    r.crashed = true;
  }
  r.crashed = r.crashed || process.exitStatus() != QProcess::NormalExit;
  r.exitCode = process.exitCode();
  r.out = process.readAllStandardOutput().toStdString();
  r.err = process.readAllStandardError().toStdString();
  return r;
}

}  // namespace sf::test
