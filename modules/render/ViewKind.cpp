#include "render/ViewKind.h"

#include <array>
#include <utility>

namespace sf::render {
namespace {

constexpr std::array<std::pair<ViewKind, const char*>, 4> kViews{{
    {ViewKind::Cloud, "cloud"}, {ViewKind::Contours, "contours"},
    {ViewKind::Heatmap, "heatmap"}, {ViewKind::Morph, "morph"}}};
constexpr std::array<std::pair<CameraPreset, const char*>, 4> kCameras{{
    {CameraPreset::Front, "front"}, {CameraPreset::Side, "side"},
    {CameraPreset::Back, "back"}, {CameraPreset::Iso, "iso"}}};

template <class Table, class Key>
const char* nameOf(const Table& table, Key key) {
  for (const auto& [k, name] : table)
    if (k == key) return name;
  return "?";
}

template <class Key, class Table>
std::optional<Key> keyOf(const Table& table, const std::string& name) {
  for (const auto& [k, n] : table)
    if (name == n) return k;
  return std::nullopt;
}

}  // namespace

const char* viewKindName(ViewKind kind) { return nameOf(kViews, kind); }
const char* cameraPresetName(CameraPreset preset) { return nameOf(kCameras, preset); }
std::optional<ViewKind> parseViewKind(const std::string& name) {
  return keyOf<ViewKind>(kViews, name);
}
std::optional<CameraPreset> parseCameraPreset(const std::string& name) {
  return keyOf<CameraPreset>(kCameras, name);
}

}  // namespace sf::render
