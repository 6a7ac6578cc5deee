#pragma once
// What every hand-written material of the views shares: one render pass in a technique for
// OpenGL 3.2 core, keyed "renderingStyle = forward", which the views' frame graph selects
// (Scene3DWidget's technique filters ask for the same key).

namespace Qt3DRender {
class QEffect;
class QFilterKey;
class QRenderPass;
}  // namespace Qt3DRender

namespace leme::views {

Qt3DRender::QFilterKey* forwardFilterKey();
Qt3DRender::QEffect* forwardEffect(Qt3DRender::QRenderPass* pass);

}  // namespace leme::views
