#include "views/3d/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <QCoreApplication>
#include <QFileInfo>
#include <assimp/Importer.hpp>

namespace leme::views {

MeshData MeshLoader::load(const QString& path, float scale, const QVector3D& offset) {
    MeshData data;
    const QString name = QFileInfo(path).fileName();
    if (!QFileInfo(path).isReadable()) {
        data.error =
            QCoreApplication::translate("MeshLoader", "Cannot read the mesh %1: no such file")
                .arg(name);
        return data;
    }
    Assimp::Importer importer;
    // Pre-transforming flattens the node hierarchy into the meshes, so one list suffices; faces
    // without normals get flat ones, as hard-edged spacecraft parts want.
    const aiScene* scene = importer.ReadFile(
        QFileInfo(path).absoluteFilePath().toStdString(),
        aiProcess_Triangulate | aiProcess_GenNormals | aiProcess_PreTransformVertices |
            aiProcess_SortByPType | aiProcess_ValidateDataStructure);
    if (scene == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 ||
        scene->mRootNode == nullptr) {
        data.error = QCoreApplication::translate("MeshLoader", "Cannot read the mesh %1: %2")
                         .arg(name, QString::fromLocal8Bit(importer.GetErrorString()));
        return data;
    }
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* mesh = scene->mMeshes[m];
        if ((mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;  // points, lines
        for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
            const aiFace& face = mesh->mFaces[f];
            if (face.mNumIndices != 3) continue;
            for (unsigned k = 0; k < 3; ++k) {
                const aiVector3D& v = mesh->mVertices[face.mIndices[k]];
                data.positions << scale * QVector3D(v.x, v.y, v.z) + offset;
                QVector3D normal;
                if (mesh->HasNormals()) {
                    const aiVector3D& n = mesh->mNormals[face.mIndices[k]];
                    normal = QVector3D(n.x, n.y, n.z).normalized();
                }
                // A negative scale mirrors the mesh; its normals turn with it.
                data.normals << (scale < 0.0f ? -normal : normal);
            }
        }
    }
    if (data.positions.isEmpty())
        data.error = QCoreApplication::translate("MeshLoader",
                                                 "Cannot read the mesh %1: it holds no triangles")
                         .arg(name);
    return data;
}

}  // namespace leme::views
