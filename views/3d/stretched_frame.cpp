#include "views/3d/stretched_frame.h"

#include <Qt3DRender/QAbstractTexture>
#include <Qt3DRender/QCullFace>
#include <Qt3DRender/QDepthTest>
#include <Qt3DRender/QLayer>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QNoDepthMask>
#include <Qt3DRender/QParameter>
#include <Qt3DRender/QRenderPass>
#include <Qt3DRender/QShaderProgram>

#include "views/3d/forward_effect.h"
#include "views/3d/vertex_mesh.h"

namespace leme::views {

namespace {

// The quad's corners are given in clip space: no camera moves it.
constexpr const char* kVertexShader = R"(#version 150 core
in vec3 vertexPosition;
out vec2 frameCoordinate;
void main() {
    frameCoordinate = vertexPosition.xy * 0.5 + 0.5;
    gl_Position = vec4(vertexPosition.xy, 0.0, 1.0);
})";

constexpr const char* kFragmentShader = R"(#version 150 core
in vec2 frameCoordinate;
uniform sampler2D frame;
out vec4 outputColour;
void main() { outputColour = vec4(texture(frame, frameCoordinate).rgb, 1.0); })";

Qt3DRender::QMaterial* makeMaterial(Qt3DRender::QAbstractTexture* frame) {
    auto* shader = new Qt3DRender::QShaderProgram;
    shader->setVertexShaderCode(kVertexShader);
    shader->setFragmentShaderCode(kFragmentShader);
    auto* pass = new Qt3DRender::QRenderPass;
    pass->setShaderProgram(shader);
    auto* noCulling = new Qt3DRender::QCullFace;
    noCulling->setMode(Qt3DRender::QCullFace::NoCulling);
    pass->addRenderState(noCulling);
    // Whatever depth the window holds, the quad covers it all.
    auto* always = new Qt3DRender::QDepthTest;
    always->setDepthFunction(Qt3DRender::QDepthTest::Always);
    pass->addRenderState(always);
    pass->addRenderState(new Qt3DRender::QNoDepthMask);

    auto* material = new Qt3DRender::QMaterial;
    material->setEffect(forwardEffect(pass));
    material->addParameter(
        new Qt3DRender::QParameter(QStringLiteral("frame"), QVariant::fromValue(frame)));
    return material;
}

}  // namespace

StretchedFrame::StretchedFrame(Qt3DRender::QAbstractTexture* frame, Qt3DRender::QLayer* layer,
                               Qt3DCore::QNode* parent)
    : Qt3DCore::QEntity(parent) {
    auto* quad = new VertexMesh(Qt3DRender::QGeometryRenderer::Triangles);
    quad->setPositions({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, -1, 0}, {1, 1, 0}, {-1, 1, 0}});
    addComponent(quad);
    addComponent(makeMaterial(frame));
    addComponent(layer);
}

}  // namespace leme::views
