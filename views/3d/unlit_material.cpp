#include "views/3d/unlit_material.h"

#include <QVector4D>
#include <Qt3DRender/QAbstractTexture>
#include <Qt3DRender/QBlendEquation>
#include <Qt3DRender/QBlendEquationArguments>
#include <Qt3DRender/QCullFace>
#include <Qt3DRender/QLineWidth>
#include <Qt3DRender/QNoDepthMask>
#include <Qt3DRender/QParameter>
#include <Qt3DRender/QRenderPass>
#include <Qt3DRender/QShaderProgram>
#include <algorithm>

#include "views/3d/forward_effect.h"
#include "views/3d/opengl_renderer.h"

namespace leme::views {

namespace {

constexpr const char* kUniformVertexShader = R"(#version 150 core
in vec3 vertexPosition;
uniform mat4 modelViewProjection;
uniform vec4 colour;
out vec4 fragmentColour;
void main() {
    fragmentColour = colour;
    gl_Position = modelViewProjection * vec4(vertexPosition, 1.0);
})";

constexpr const char* kPerVertexVertexShader = R"(#version 150 core
in vec3 vertexPosition;
in vec4 vertexColor;
uniform mat4 modelViewProjection;
out vec4 fragmentColour;
void main() {
    fragmentColour = vertexColor;
    gl_Position = modelViewProjection * vec4(vertexPosition, 1.0);
})";

constexpr const char* kTextureVertexShader = R"(#version 150 core
in vec3 vertexPosition;
in vec2 vertexTexCoord;
uniform mat4 modelViewProjection;
out vec2 textureCoordinate;
void main() {
    textureCoordinate = vertexTexCoord;
    gl_Position = modelViewProjection * vec4(vertexPosition, 1.0);
})";

constexpr const char* kTextureFragmentShader = R"(#version 150 core
in vec2 textureCoordinate;
uniform sampler2D colours;
out vec4 outputColour;
void main() {
    outputColour = texture(colours, textureCoordinate);
    if (outputColour.a <= 0.0) discard;
})";

constexpr const char* kFragmentShader = R"(#version 150 core
in vec4 fragmentColour;
out vec4 outputColour;
void main() { outputColour = fragmentColour; })";

QVector4D toVector(const QColor& colour) {
    return {static_cast<float>(colour.redF()), static_cast<float>(colour.greenF()),
            static_cast<float>(colour.blueF()), static_cast<float>(colour.alphaF())};
}

}  // namespace

UnlitMaterial::UnlitMaterial(const QColor& colour, Qt3DCore::QNode* parent, Colouring colouring)
    : Qt3DRender::QMaterial(parent),
      colour_(colour),
      translucent_(colour.alphaF() < 1.0 || colouring != Colouring::Uniform),
      colourParameter_(new Qt3DRender::QParameter(QStringLiteral("colour"), toVector(colour))),
      lineWidth_(new Qt3DRender::QLineWidth) {
    auto* shader = new Qt3DRender::QShaderProgram;
    shader->setVertexShaderCode(colouring == Colouring::Uniform     ? kUniformVertexShader
                                : colouring == Colouring::PerVertex ? kPerVertexVertexShader
                                                                    : kTextureVertexShader);
    shader->setFragmentShaderCode(colouring == Colouring::Texture ? kTextureFragmentShader
                                                                  : kFragmentShader);

    auto* pass = new Qt3DRender::QRenderPass;
    pass->setShaderProgram(shader);
    auto* noCulling = new Qt3DRender::QCullFace;
    noCulling->setMode(Qt3DRender::QCullFace::NoCulling);
    pass->addRenderState(noCulling);
    lineWidth_->setValue(1.0f);
    pass->addRenderState(lineWidth_);
    // Translucent only when asked: opaque annotations must still write depth to hide what is
    // behind them.
    if (translucent_) {
        auto* blend = new Qt3DRender::QBlendEquationArguments;
        blend->setSourceRgba(Qt3DRender::QBlendEquationArguments::SourceAlpha);
        blend->setDestinationRgba(Qt3DRender::QBlendEquationArguments::OneMinusSourceAlpha);
        pass->addRenderState(blend);
        auto* equation = new Qt3DRender::QBlendEquation;
        equation->setBlendFunction(Qt3DRender::QBlendEquation::Add);
        pass->addRenderState(equation);
        pass->addRenderState(new Qt3DRender::QNoDepthMask);
    }

    setEffect(forwardEffect(pass));
    addParameter(colourParameter_);
}

void UnlitMaterial::setColour(const QColor& colour) {
    colour_ = colour;
    colourParameter_->setValue(toVector(colour));
}

void UnlitMaterial::setTexture(Qt3DRender::QAbstractTexture* texture) {
    texture->setParent(this);
    addParameter(new Qt3DRender::QParameter(QStringLiteral("colours"), texture));
}

void UnlitMaterial::setLineWidth(float width) {
    // Drawn smaller then stretched (renderScale()): the same width on the screen.
    lineWidth_->setValue(std::max(1.0f, width * static_cast<float>(renderScale())));
}

}  // namespace leme::views
