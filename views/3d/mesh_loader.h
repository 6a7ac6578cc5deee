#pragma once
// Reads a spacecraft mesh with Assimp (glTF, OBJ, STL and whatever else it knows) into one flat
// triangle list in the body frame: every node's transform applied, then `scale` and `offset`
// (so a CAD model in millimetres or with its origin elsewhere sits on the body centre). Pure
// CPU work without Qt 3D, so it can run off the GUI thread. A file named .gltf, .glb, .obj or
// .stl (the formats the attitude view lists) is read by that format's readers only, never as
// another format Assimp's detection would guess; an OBJ without a face line is refused before
// Assimp. Any other name is left to Assimp's detection.

#include <QByteArray>
#include <QList>
#include <QString>
#include <QVector3D>

namespace leme::views {

struct MeshData {
    QList<QVector3D> positions;  // three per triangle, m
    QList<QVector3D> normals;    // one per position, unit
    QString error;               // empty when the file was read
    bool ok() const { return error.isEmpty() && !positions.isEmpty(); }
};

class MeshLoader {
  public:
    static MeshData load(const QString& path, float scale = 1.0f,
                         const QVector3D& offset = QVector3D());
    // The same from a file's bytes in memory (what tests/fuzz/fuzz_mesh reads): `format` is the
    // extension that picks Assimp's reader ("gltf", "glb", "obj", "stl"), `name` names the mesh
    // in the error. Only these bytes are read: a file they refer to (an OBJ's materials, a
    // glTF's external buffer) is not opened, so a glTF must hold its buffers (data: URIs or .glb).
    static MeshData loadFromMemory(const QByteArray& bytes, const QString& format,
                                   const QString& name, float scale = 1.0f,
                                   const QVector3D& offset = QVector3D());
};

}  // namespace leme::views
