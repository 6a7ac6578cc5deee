#pragma once
// Which OpenGL the 3D views will get, asked once of a throwaway context.

namespace leme::views {

// True when OpenGL is Mesa's software rasterizer (llvmpipe, softpipe): no GPU, every pixel is
// drawn by the CPU. False when it is a GPU, or when there is no OpenGL to ask (offscreen).
bool openGLIsSoftware();

// The fraction of a 3D window's width and height its scene is drawn at, then stretched over it:
// 0.5 without a GPU, where Qt 6 renders on the GUI thread and Mesa's time per frame follows the
// pixels (a quarter of them halves the worst frame on the first screen); 1 with a GPU.
// LEME_3D_RENDER_SCALE (0.1-1) overrides it.
double renderScale();

}  // namespace leme::views
