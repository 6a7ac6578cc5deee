#pragma once
// Which OpenGL the 3D views will get, asked once of a throwaway context.

namespace leme::views {

// True when OpenGL is Mesa's software rasterizer (llvmpipe, softpipe): no GPU, every pixel is
// drawn by the CPU. False when it is a GPU, or when there is no OpenGL to ask (offscreen).
bool openGLIsSoftware();

}  // namespace leme::views
