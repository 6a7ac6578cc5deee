#pragma once
// A texture image that is a QImage in memory, replaced whole by setImage (Qt 3D's own
// QTextureImage reads files, QPaintedTextureImage goes through a QPainter and premultiplies).
// Each setImage uploads once: Qt 3D compares generators, and each image has its own serial.
// Scanline 0 becomes texture row 0, at texture coordinate v = 0.

#include <QImage>
#include <Qt3DRender/QAbstractTextureImage>

namespace leme::views {

class ImageTexture : public Qt3DRender::QAbstractTextureImage {
    Q_OBJECT
  public:
    explicit ImageTexture(Qt3DCore::QNode* parent = nullptr);

    void setImage(const QImage& image);
    const QImage& image() const { return image_; }

  protected:
    Qt3DRender::QTextureImageDataGeneratorPtr dataGenerator() const override;

  private:
    QImage image_;
    quint64 serial_ = 0;
};

}  // namespace leme::views
