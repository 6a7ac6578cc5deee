#include "views/3d/opengl_renderer.h"

#include <QByteArray>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <algorithm>

namespace leme::views {

namespace {

struct Driver {
    bool available = false;
    bool software = false;
};

Driver askTheDriver() {
    QOpenGLContext context;
    if (!context.create()) return {};
    QOffscreenSurface surface;
    surface.setFormat(context.format());
    surface.create();
    if (!surface.isValid() || !context.makeCurrent(&surface)) return {};
    const auto* name = context.functions()->glGetString(GL_RENDERER);
    const QByteArray renderer =
        name ? QByteArray(reinterpret_cast<const char*>(name)).toLower() : QByteArray();
    context.doneCurrent();
    return {.available = true,
            .software = renderer.contains("llvmpipe") || renderer.contains("softpipe") ||
                        renderer.contains("software")};
}

const Driver& driver() {
    static const Driver answer = askTheDriver();
    return answer;
}

}  // namespace

bool openGLIsSoftware() { return driver().software; }

bool openGLIsAvailable() { return driver().available; }

double renderScale() {
    static const double scale = [] {
        bool given = false;
        const double chosen = qEnvironmentVariable("LEME_3D_RENDER_SCALE").toDouble(&given);
        if (given) return std::clamp(chosen, 0.1, 1.0);
        return openGLIsSoftware() ? 0.5 : 1.0;
    }();
    return scale;
}

}  // namespace leme::views
