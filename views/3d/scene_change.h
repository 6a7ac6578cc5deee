#pragma once
// Held by the GUI thread while it changes a 3D view's scene (its Qt 3D nodes): the view's render
// thread reads them only while it does not (scene_render_thread.h). When the outermost change
// ends, the view asks for a frame that shows it. The views' setters take one, so callers need
// not; the feeder takes one with std::try_to_lock and feeds later when a frame is being drawn.

#include <mutex>

namespace leme::views {

class Scene3DWidget;

class SceneChange {
  public:
    // Waits for a frame step in progress (one frame at most).
    explicit SceneChange(Scene3DWidget& view);
    // Does not wait: owns() tells whether the scene may be changed now.
    SceneChange(Scene3DWidget& view, std::try_to_lock_t);
    ~SceneChange();
    SceneChange(const SceneChange&) = delete;
    SceneChange& operator=(const SceneChange&) = delete;

    bool owns() const { return lock_.owns_lock(); }

  private:
    Scene3DWidget& view_;
    std::unique_lock<std::recursive_mutex> lock_;
};

}  // namespace leme::views
