// Body meshes (views/3d/mesh_loader.cpp): any bytes give triangles or a message; nothing crashes.
// Each input is read as the format it looks like, as a user's file would be named for the
// attitude view's dialog (.glb, .gltf, .stl, .obj), by that format's Assimp readers only, as a
// file so named is read from disk (an OBJ without a face line is refused before Assimp). Assimp
// is the system's, not instrumented: libFuzzer sees the coverage of Leme's code only, and
// AddressSanitizer catches a bad access inside Assimp only where it goes through memcpy, malloc
// or free.
#include <cstdlib>
#include <cstring>

#include "tests/fuzz/fuzz_input.h"
#include "views/3d/mesh_loader.h"

using leme::views::MeshData;
using leme::views::MeshLoader;

namespace {

const char* formatOf(const std::uint8_t* data, std::size_t size) {
    const auto starts = [&](const char* magic) {
        return size >= std::strlen(magic) && std::memcmp(data, magic, std::strlen(magic)) == 0;
    };
    if (starts("glTF")) return "glb";
    std::size_t first = 0;
    while (first < size && std::strchr(" \t\r\n", data[first]) != nullptr) ++first;
    if (first < size && data[first] == '{') return "gltf";
    // ASCII STL, or binary: an 80-byte header, a facet count, 50 bytes a facet.
    if (starts("solid") || (size >= 84 && (size - 84) % 50 == 0)) return "stl";
    return "obj";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QByteArray bytes =
        QByteArray::fromRawData(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    const QString format = QString::fromLatin1(formatOf(data, size));
    const MeshData mesh =
        MeshLoader::loadFromMemory(bytes, format, QStringLiteral("fuzz.") + format);
    // What the attitude view then relies on: a normal for every corner, a message or triangles.
    if (mesh.normals.size() != mesh.positions.size()) std::abort();
    if (mesh.positions.size() % 3 != 0) std::abort();
    if (mesh.ok() == mesh.positions.isEmpty()) std::abort();
    if (!mesh.positions.isEmpty() && !mesh.error.isEmpty()) std::abort();
    return 0;
}
