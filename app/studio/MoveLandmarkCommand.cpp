#include "MoveLandmarkCommand.h"

#include "StudioSession.h"

namespace sf::studio {

MoveLandmarkCommand::MoveLandmarkCommand(StudioSession& session, int scanIndex, std::string name,
                                         Landmark before, bool wasManual, Vec3 position,
                                         std::function<bool(int)> rerun)
    : session_(session), scanIndex_(scanIndex), name_(std::move(name)), before_(before),
      wasManual_(wasManual), position_(position), rerun_(std::move(rerun)) {
  setText(QString("move %1").arg(QString::fromStdString(name_).replace('_', ' ')));
}

void MoveLandmarkCommand::redo() {
  session_.setManualLandmark(scanIndex_, name_, position_);
  rerunOrRefresh();
}

void MoveLandmarkCommand::undo() {
  session_.restoreLandmark(scanIndex_, name_, before_, wasManual_);
  rerunOrRefresh();
}

void MoveLandmarkCommand::rerunOrRefresh() {
  if (!rerun_ || !rerun_(scanIndex_)) session_.notifyScanUpdated(scanIndex_);
}

}  // namespace sf::studio
