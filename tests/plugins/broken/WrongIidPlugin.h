#pragma once
// Built for the old step interface 0.9: the manager must say "incompatible".
#include <QObject>

class WrongIidPlugin : public QObject {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID "org.shapefactor.StepPlugin/0.9" FILE "wrong_iid.json")
};
