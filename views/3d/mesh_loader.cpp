#include "views/3d/mesh_loader.h"

#include <assimp/BaseImporter.h>
#include <assimp/DefaultIOSystem.h>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <cstdint>
#include <optional>
#include <set>
#include <string>

namespace leme::views {

namespace {

// Pre-transforming flattens the node hierarchy into the meshes, so one list suffices; faces
// without normals get flat ones, as hard-edged spacecraft parts want. Validation first checks
// every face's indices against its mesh's vertices, which the copy below relies on.
constexpr unsigned kPostProcessing = aiProcess_Triangulate | aiProcess_GenNormals |
                                     aiProcess_PreTransformVertices | aiProcess_SortByPType |
                                     aiProcess_ValidateDataStructure;

// What Assimp may open: from disk, every file but an OBJ's materials; from memory, the one file.
// A body mesh needs no materials (the view paints it its own colour), and Assimp 5.2's MTL reader
// dereferences a null material when a map (map_Kd, bump, norm) comes before the first newmtl:
// a bad .mtl beside an OBJ crashed the workbench (test_mesh_loader, tests/fuzz/regressions/mesh).
class MeshFiles : public Assimp::IOSystem {
  public:
    MeshFiles() = default;
    MeshFiles(std::string name, const QByteArray& bytes) : name_(std::move(name)), bytes_(bytes) {}

    bool Exists(const char* file) const override {
        if (name_) return file == *name_;
        return !isMaterials(file) && disk_.Exists(file);
    }
    char getOsSeparator() const override { return disk_.getOsSeparator(); }
    Assimp::IOStream* Open(const char* file, const char* mode) override {
        if (name_) {
            if (file != *name_) return nullptr;
            return new Assimp::MemoryIOStream(
                reinterpret_cast<const std::uint8_t*>(bytes_.constData()),
                static_cast<std::size_t>(bytes_.size()));
        }
        return isMaterials(file) ? nullptr : disk_.Open(file, mode);
    }
    void Close(Assimp::IOStream* stream) override { delete stream; }

  private:
    static bool isMaterials(const char* file) {
        return QString::fromLocal8Bit(file).endsWith(QLatin1String(".mtl"), Qt::CaseInsensitive);
    }

    Assimp::DefaultIOSystem disk_;
    std::optional<std::string> name_;  // set when reading from memory
    QByteArray bytes_;
};

MeshData refused(const QString& name, const QString& why) {
    MeshData data;
    data.error =
        QCoreApplication::translate("MeshLoader", "Cannot read the mesh %1: %2").arg(name, why);
    return data;
}

// A binary glTF (.glb) says how long it and its first (JSON) chunk are, and Assimp 5.2 allocates
// that chunk before it compares it with the file: a 1 KB .glb claiming a 3.5 GB chunk took 4 GB
// and 20 s (found by tests/fuzz/fuzz_mesh). Checked here first; an error, or empty when it fits.
QString glbTooLong(const QByteArray& head, qint64 fileSize) {
    if (head.size() < 20 || !head.startsWith("glTF")) return {};
    const auto word = [&](int at) {
        quint32 v = 0;
        for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<quint8>(head[at + i]);
        return static_cast<qint64>(v);
    };
    // magic, version, total length; then the first chunk's length and type.
    if (word(8) <= fileSize && word(12) <= fileSize - 20) return {};
    return QCoreApplication::translate("MeshLoader",
                                       "its glb header asks for more bytes than the %1 it holds")
        .arg(fileSize);
}

// The formats the attitude view's dialog lists. A file named as one of them is read by that
// format's readers only: when they refused the bytes, Assimp went on to ask every other reader
// whether it knew them, and a broken .gltf with a "v " in its first 200 bytes was then read as
// an OBJ (and paid that reader's 32 MB of buffers, below). Any other name keeps Assimp's own
// detection, so whatever else Assimp reads still opens through "All files".
bool listedFormat(const std::string& extension) {
    return extension == "gltf" || extension == "glb" || extension == "obj" || extension == "stl";
}

// Leaves `importer` only the readers that claim `extension` (lower case); the removed ones are
// no longer the importer's to delete.
void keepReadersOf(Assimp::Importer& importer, const std::string& extension) {
    for (std::size_t i = importer.GetImporterCount(); i-- > 0;) {
        Assimp::BaseImporter* reader = importer.GetImporter(i);
        std::set<std::string> extensions;
        reader->GetExtensionList(extensions);
        if (extensions.count(extension) != 0) continue;
        if (importer.UnregisterLoader(reader) == aiReturn_SUCCESS) delete reader;
    }
}

// Any of \n \r \f \0 ends a line for Assimp's OBJ reader.
bool endsObjLine(char c) { return c == '\n' || c == '\r' || c == '\f' || c == '\0'; }

// Calls `atWord(i)` with the index of each line's first character that is not a blank, until it
// returns true; returns whether it did.
template <typename AtWord>
bool findLineWord(const QByteArray& text, AtWord atWord) {
    bool lineStart = true;
    for (qsizetype i = 0; i < text.size(); ++i) {
        if (endsObjLine(text[i])) {
            lineStart = true;
        } else if (lineStart && text[i] != ' ' && text[i] != '\t') {
            if (atWord(i)) return true;
            lineStart = false;
        }
    }
    return false;
}

// An OBJ's material libraries are not read at all: the view paints the body its own colour, and
// Assimp 5.2's MTL reader writes through a null material when a map (bump, map_Kd) comes before
// the first newmtl. Refusing .mtl files was not enough: `mtllib body.obj` names the OBJ itself,
// which was then read as its own materials (found by tests/fuzz/fuzz_mesh). So every mtllib line
// becomes a comment. A backslash before a line's end joins the next line: the joins are made
// here first, so the reader has none left to make and its lines are the ones scanned.
QByteArray withoutMaterialLibraries(const QByteArray& obj) {
    QByteArray joined;
    joined.reserve(obj.size());
    for (qsizetype i = 0; i < obj.size();) {
        if (joined.endsWith('\\') && endsObjLine(obj[i])) {
            joined.chop(1);
            while (i < obj.size() && endsObjLine(obj[i]) && obj[i] != '\n') ++i;
            if (i < obj.size() && obj[i] == '\n') ++i;
            continue;
        }
        joined.append(obj[i++]);
    }
    findLineWord(joined, [&](qsizetype i) {
        if (joined.mid(i, 6) == "mtllib") joined[i] = '#';
        return false;
    });
    return joined;
}

// An OBJ holds triangles in its face statements only: a line whose first word is `f`. Assimp
// 5.2's OBJ reader allocates and fills two 16 MB buffers for any file, however small, before it
// reads a line (13 ms a file under AddressSanitizer, 1.3 ms without), so a file named .obj with
// no face line at all (text of another kind, a binary file) is refused before Assimp, with the
// message Assimp's empty scene would have given. Lenient on purpose: any `f` that starts a line
// after blanks counts, also where Assimp's line continuations would join it to the line before.
bool hasFaceLine(const QByteArray& obj) {
    return findLineWord(obj, [&](qsizetype i) { return obj[i] == 'f'; });
}

MeshData noTriangles(const QString& name) {
    MeshData data;
    data.error =
        QCoreApplication::translate("MeshLoader", "Cannot read the mesh %1: it holds no triangles")
            .arg(name);
    return data;
}

MeshData triangles(const Assimp::Importer& importer, const aiScene* scene, const QString& name,
                   float scale, const QVector3D& offset) {
    MeshData data;
    if (scene == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 ||
        scene->mRootNode == nullptr) {
        return refused(name, QString::fromLocal8Bit(importer.GetErrorString()));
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
    if (data.positions.isEmpty()) return noTriangles(name);
    return data;
}

}  // namespace

MeshData MeshLoader::load(const QString& path, float scale, const QVector3D& offset) {
    const QString name = QFileInfo(path).fileName();
    if (!QFileInfo(path).isReadable()) {
        MeshData data;
        data.error =
            QCoreApplication::translate("MeshLoader", "Cannot read the mesh %1: no such file")
                .arg(name);
        return data;
    }
    const std::string extension = QFileInfo(path).suffix().toLower().toStdString();
    QFile file(path);
    if (extension == "obj") {
        // An OBJ needs no other file (its materials are not read): it is read as bytes, which
        // lets its mtllib lines go first (withoutMaterialLibraries).
        if (!file.open(QIODevice::ReadOnly)) return refused(name, file.errorString());
        return loadFromMemory(file.readAll(), QStringLiteral("obj"), name, scale, offset);
    }
    QString tooLong;
    if (file.open(QIODevice::ReadOnly)) tooLong = glbTooLong(file.read(20), file.size());
    file.close();
    if (!tooLong.isEmpty()) return refused(name, tooLong);
    Assimp::Importer importer;
    importer.SetIOHandler(new MeshFiles);  // the importer owns it
    if (listedFormat(extension)) keepReadersOf(importer, extension);
    const aiScene* scene =
        importer.ReadFile(QFileInfo(path).absoluteFilePath().toStdString(), kPostProcessing);
    return triangles(importer, scene, name, scale, offset);
}

MeshData MeshLoader::loadFromMemory(const QByteArray& bytes, const QString& format,
                                    const QString& name, float scale, const QVector3D& offset) {
    // Not Assimp's ReadFileFromMemory: its memory file system serves the bytes under any name
    // with its magic prefix, so an OBJ's fallback materials file was the OBJ again.
    if (const QString tooLong = glbTooLong(bytes.left(20), bytes.size()); !tooLong.isEmpty())
        return refused(name, tooLong);
    const std::string extension = format.toLower().toStdString();
    if (extension == "obj" && !hasFaceLine(bytes)) return noTriangles(name);
    const std::string file = "mesh." + extension;
    Assimp::Importer importer;
    importer.SetIOHandler(
        new MeshFiles(file, extension == "obj" ? withoutMaterialLibraries(bytes) : bytes));
    if (listedFormat(extension)) keepReadersOf(importer, extension);
    const aiScene* scene = importer.ReadFile(file, kPostProcessing);
    return triangles(importer, scene, name, scale, offset);
}

}  // namespace leme::views
