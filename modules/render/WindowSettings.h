#pragma once
// The render-window settings shared by every view (the Studio's widgets, the
// offscreen figures and the speed benchmark), so the benchmark measures what
// the user sees. Under Mesa llvmpipe every sample is shaded in software:
// VTK's default 8x MSAA made a mesh frame about four times slower.
class vtkRenderWindow;
class vtkRenderer;

namespace sf::render {

// No multisampling, no point/line/polygon smoothing; on `renderer` (optional)
// no FXAA and no depth peeling (the views have no translucent geometry).
void applyWindowSettings(vtkRenderWindow* window, vtkRenderer* renderer = nullptr);

// Process-wide, once at start-up of a program that renders interactively
// (core/HeapReuse.h):
// keeps freed heap memory for reuse instead of returning it to the system.
// llvmpipe allocates and frees its large per-frame buffers on every draw; with
// glibc's defaults those come from fresh mmap pages, and the page faults cost
// the main thread up to ~70 ms a frame for the 320k-point cloud. The price is
// that the process keeps its peak heap size.
void applyProcessSettings();

}  // namespace sf::render
