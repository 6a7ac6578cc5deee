#pragma once
// A material that ignores lights: lines, labels, masks and layers must keep their exact colour
// whatever the viewing angle, so that they read as annotations (and tests can find them by colour).
// Either one uniform colour, the vertices' own colours (attribute vertexColor, RGBA), or a
// texture's at the vertices' texture coordinates (a texel is a flat colour when the texture
// samples Nearest; alpha 0 draws nothing); alpha below 1 blends over what is behind.

#include <QColor>
#include <Qt3DRender/QMaterial>

namespace Qt3DRender {
class QAbstractTexture;
class QParameter;
class QLineWidth;
}  // namespace Qt3DRender

namespace leme::views {

class UnlitMaterial : public Qt3DRender::QMaterial {
    Q_OBJECT
  public:
    enum class Colouring { Uniform, PerVertex, Texture };

    explicit UnlitMaterial(const QColor& colour, Qt3DCore::QNode* parent = nullptr,
                           Colouring colouring = Colouring::Uniform);

    void setColour(const QColor& colour);
    // Colouring::Texture: what it samples (a child of the material from then on).
    void setTexture(Qt3DRender::QAbstractTexture* texture);
    QColor colour() const { return colour_; }
    // Blended (drawn after the opaque scene by Scene3DWidget's frame graph).
    bool translucent() const { return translucent_; }
    // Screen pixels; Mesa honours wide lines in the core profile.
    void setLineWidth(float width);

  private:
    QColor colour_;
    bool translucent_;
    Qt3DRender::QParameter* colourParameter_;
    Qt3DRender::QLineWidth* lineWidth_;
};

}  // namespace leme::views
