#pragma once
// The studio project (JSON): scans (paths relative to the project file), the
// chosen step per kind, parameter values per step and manual landmark edits.
// Results are not stored; a project reruns from its scans.
#include <QString>

namespace sf::studio {

class StudioSession;

// Throws sf::Error (BadInput) naming the file if it cannot be written.
void saveProject(const StudioSession& session, const QString& path);
// Replaces the session's scans and configuration. Throws sf::Error (BadInput)
// naming the file for unreadable JSON, a wrong format, an unknown step or a
// bad parameter value; the session is unchanged then. Scan files that are
// missing are skipped; the rest loads, then an Error lists the missing ones.
void loadProject(StudioSession& session, const QString& path);

}  // namespace sf::studio
