#pragma once
// Which OpenGL the 3D views will get, asked once of a throwaway context.

namespace leme::views {

// True when OpenGL is Mesa's software rasterizer (llvmpipe, softpipe): no GPU, every pixel is
// drawn by the CPU. False when it is a GPU, or when there is no OpenGL to ask (offscreen).
bool openGLIsSoftware();
// True when an OpenGL context can be made current at all (not on the offscreen platform).
bool openGLIsAvailable();

// The fraction of a 3D view's width and height its scene is drawn at, then stretched over it:
// 0.5 without a GPU, where Mesa draws every pixel on the CPU the simulation also needs (a quarter
// of the pixels takes the first screen's worst GUI lateness from 29-45 ms to 24-38 ms); 1 with
// a GPU. LEME_3D_RENDER_SCALE (0.1-1) overrides it.
double renderScale();

}  // namespace leme::views
