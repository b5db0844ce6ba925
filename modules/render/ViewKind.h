#pragma once
// What a figure shows and from where. Camera presets are in the body frame
// (mm, Z up, the subject faces -Y, +X = subject's own left).
#include <optional>
#include <string>

namespace sf::render {

enum class ViewKind { Cloud, Contours, Heatmap, Morph };

// Front: camera on -Y looking towards +Y (sees the subject's face).
// Side: camera on +X (the subject's left) looking towards -X.
// Back: camera on +Y looking towards -Y.
// Iso: camera front-left-above, looking at the body centre.
enum class CameraPreset { Front, Side, Back, Iso };

const char* viewKindName(ViewKind kind);          // "cloud", "contours", ...
const char* cameraPresetName(CameraPreset preset);  // "front", "side", ...
// Case-sensitive lower-case names as above; nullopt for anything else.
std::optional<ViewKind> parseViewKind(const std::string& name);
std::optional<CameraPreset> parseCameraPreset(const std::string& name);

}  // namespace sf::render
