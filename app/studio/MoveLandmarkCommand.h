#pragma once
// Undoable landmark correction: redo places the landmark (a manual edit),
// undo restores what it was; both ask for the later steps to rerun. `rerun`
// returns whether a rerun will follow: its end refreshes the views, so the
// views are refreshed now only without one (one redraw per drop, not two; the
// drag's preview already shows the landmark where it was dropped).
#include "core/Landmarks.h"
#include <QUndoCommand>
#include <functional>
#include <string>

namespace sf::studio {

class StudioSession;

class MoveLandmarkCommand : public QUndoCommand {
public:
  MoveLandmarkCommand(StudioSession& session, int scanIndex, std::string name, Landmark before,
                      bool wasManual, Vec3 position, std::function<bool(int)> rerun);
  void redo() override;
  void undo() override;

private:
  void rerunOrRefresh();

  StudioSession& session_;
  int scanIndex_;
  std::string name_;
  Landmark before_;
  bool wasManual_;
  Vec3 position_;
  std::function<bool(int)> rerun_;
};

}  // namespace sf::studio
