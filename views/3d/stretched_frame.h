#pragma once
// The scene drawn smaller, stretched over the whole window: a quad in clip space that samples
// the smaller target's colour texture. Qt 3D's own framebuffer blit would be the obvious tool,
// but in Qt 6.4 it blits depth and stencil with the colour and swaps the filter names, so the
// driver refuses a stretched blit.

#include <Qt3DCore/QEntity>

namespace Qt3DRender {
class QAbstractTexture;
class QLayer;
}  // namespace Qt3DRender

namespace leme::views {

class StretchedFrame : public Qt3DCore::QEntity {
    Q_OBJECT
  public:
    // Draws `frame` over the window in the frame-graph branch that accepts `layer`.
    StretchedFrame(Qt3DRender::QAbstractTexture* frame, Qt3DRender::QLayer* layer,
                   Qt3DCore::QNode* parent);
};

}  // namespace leme::views
