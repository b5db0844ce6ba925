#pragma once
// The OpenGL format VTK needs; must be set before the QApplication exists
// (docs/QT6-VTK.md).
namespace sf::studio {
void setDefaultSurfaceFormat();
}
