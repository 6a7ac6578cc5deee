#include "views/3d/image_texture.h"

#include <Qt3DRender/QTextureImageData>
#include <Qt3DRender/QTextureImageDataGenerator>
#include <atomic>

namespace leme::views {

namespace {

std::atomic<quint64> nextSerial{1};

// Runs on a Qt 3D thread: it holds its own (implicitly shared, read-only) copy of the image.
class ImageGenerator : public Qt3DRender::QTextureImageDataGenerator {
  public:
    ImageGenerator(QImage image, quint64 serial) : image_(std::move(image)), serial_(serial) {}

    Qt3DRender::QTextureImageDataPtr operator()() override {
        auto data = Qt3DRender::QTextureImageDataPtr::create();
        data->setImage(image_);
        return data;
    }

    bool operator==(const Qt3DRender::QTextureImageDataGenerator& other) const override {
        const auto* same = functor_cast<ImageGenerator>(&other);
        return same && same->serial_ == serial_;
    }

    QT3D_FUNCTOR(ImageGenerator)

  private:
    QImage image_;
    quint64 serial_;
};

}  // namespace

ImageTexture::ImageTexture(Qt3DCore::QNode* parent) : Qt3DRender::QAbstractTextureImage(parent) {}

void ImageTexture::setImage(const QImage& image) {
    image_ = image;
    serial_ = nextSerial.fetch_add(1);
    notifyDataGeneratorChanged();
}

Qt3DRender::QTextureImageDataGeneratorPtr ImageTexture::dataGenerator() const {
    return Qt3DRender::QTextureImageDataGeneratorPtr(new ImageGenerator(image_, serial_));
}

}  // namespace leme::views
