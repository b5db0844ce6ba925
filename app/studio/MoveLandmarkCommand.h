#pragma once
// Undoable landmark correction: redo places the landmark (a manual edit),
// undo restores what it was; both ask for the later steps to rerun.
#include "core/Landmarks.h"
#include <QUndoCommand>
#include <functional>
#include <string>

namespace sf::studio {

class StudioSession;

class MoveLandmarkCommand : public QUndoCommand {
public:
  MoveLandmarkCommand(StudioSession& session, int scanIndex, std::string name, Landmark before,
                      bool wasManual, Vec3 position, std::function<void(int)> rerun);
  void redo() override;
  void undo() override;

private:
  StudioSession& session_;
  int scanIndex_;
  std::string name_;
  Landmark before_;
  bool wasManual_;
  Vec3 position_;
  std::function<void(int)> rerun_;
};

}  // namespace sf::studio
