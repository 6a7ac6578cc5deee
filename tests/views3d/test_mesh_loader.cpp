// The body mesh loader (issue 8): Assimp reads the small glTF and OBJ shipped in resources/meshes
// and an STL, with their node transforms, scale and offset, from a file or from memory, and
// refuses a broken or missing file with a message that names it; a file named as one of the
// formats the view lists is read as that format only, and an OBJ without faces is refused early.

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "views/3d/mesh_loader.h"

using leme::views::MeshData;
using leme::views::MeshLoader;

namespace {

QString resource(const char* name) {
    return QStringLiteral(LEME_RESOURCE_DIR "/meshes/") + QLatin1String(name);
}

// Smallest and largest corner of the mesh's box.
std::pair<QVector3D, QVector3D> bounds(const MeshData& mesh) {
    QVector3D low(1e9f, 1e9f, 1e9f), high(-1e9f, -1e9f, -1e9f);
    for (const QVector3D& p : mesh.positions) {
        for (int i = 0; i < 3; ++i) {
            low[i] = std::min(low[i], p[i]);
            high[i] = std::max(high[i], p[i]);
        }
    }
    return {low, high};
}

bool near(const QVector3D& a, const QVector3D& b) { return (a - b).length() < 1e-5f; }

}  // namespace

class MeshLoaderTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void readsTheGltf() {
        // Platform [-0.5, 0.5]^3 and payload 0.6 m on +Z, as css_assembly_shadow.h: 2 x 12 faces.
        const MeshData mesh = MeshLoader::load(resource("spacecraft_body.gltf"));
        QVERIFY2(mesh.ok(), qPrintable(mesh.error));
        QCOMPARE(mesh.positions.size(), 2 * 12 * 3);
        QCOMPARE(mesh.normals.size(), mesh.positions.size());
        const auto [low, high] = bounds(mesh);
        QVERIFY(near(low, QVector3D(-0.5f, -0.5f, -0.5f)));
        QVERIFY(near(high, QVector3D(0.5f, 0.5f, 1.1f)));
        for (const QVector3D& n : mesh.normals) QVERIFY(std::abs(n.length() - 1.0f) < 1e-4f);
    }

    void readsTheObjWithScaleAndOffset() {
        // The 1 m bus (6 quads, 12 triangles) and its 4-sided mast (apex at z = 1).
        const MeshData plain = MeshLoader::load(resource("spacecraft_bus.obj"));
        QVERIFY2(plain.ok(), qPrintable(plain.error));
        QCOMPARE(plain.positions.size(), (12 + 4) * 3);
        const MeshData moved =
            MeshLoader::load(resource("spacecraft_bus.obj"), 0.5f, QVector3D(1.0f, 0.0f, -0.25f));
        QVERIFY(moved.ok());
        const auto [low, high] = bounds(moved);
        QVERIFY(near(low, QVector3D(0.75f, -0.25f, -0.5f)));
        QVERIFY(near(high, QVector3D(1.25f, 0.25f, 0.25f)));
    }

    void readsAnAsciiStl() {
        // One facet of an ASCII STL in millimetres, brought to metres by the scale.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath(QStringLiteral("fin.stl"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(
            "solid fin\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"
            "   vertex 1000 0 0\n   vertex 0 500 0\n  endloop\n endfacet\nendsolid fin\n");
        file.close();
        const MeshData mesh = MeshLoader::load(path, 0.001f);
        QVERIFY2(mesh.ok(), qPrintable(mesh.error));
        QCOMPARE(mesh.positions.size(), 3);
        const auto [low, high] = bounds(mesh);
        QVERIFY(near(low, QVector3D(0.0f, 0.0f, 0.0f)));
        QVERIFY(near(high, QVector3D(1.0f, 0.5f, 0.0f)));
        QVERIFY(near(mesh.normals.front(), QVector3D(0.0f, 0.0f, 1.0f)));
    }

    void refusesABrokenFile() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath(QStringLiteral("broken-body.gltf"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(R"({"asset": {"version": "2.0"}, "meshes": [{"primitives": [)");
        file.close();
        const MeshData mesh = MeshLoader::load(path);
        QVERIFY(!mesh.ok());
        QVERIFY(mesh.positions.isEmpty());
        QVERIFY2(mesh.error.contains(QStringLiteral("broken-body.gltf")), qPrintable(mesh.error));

        const MeshData missing = MeshLoader::load(dir.filePath(QStringLiteral("none.obj")));
        QVERIFY(!missing.ok());
        QVERIFY2(missing.error.contains(QStringLiteral("none.obj")), qPrintable(missing.error));
    }

    void leavesAnObjsMaterialsUnread() {
        // Assimp 5.2's MTL reader crashed on a map before the first newmtl (found by fuzz_mesh):
        // the body needs no materials, so the .mtl beside the OBJ is not read at all.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QFile obj(dir.filePath(QStringLiteral("panel.obj")));
        QVERIFY(obj.open(QIODevice::WriteOnly));
        obj.write("mtllib panel.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl cells\nf 1 2 3\n");
        obj.close();
        QFile mtl(dir.filePath(QStringLiteral("panel.mtl")));
        QVERIFY(mtl.open(QIODevice::WriteOnly));
        mtl.write("# a map before any newmtl\nmap_Kd cells.png\n");
        mtl.close();
        const MeshData mesh = MeshLoader::load(obj.fileName());
        QVERIFY2(mesh.ok(), qPrintable(mesh.error));
        QCOMPARE(mesh.positions.size(), 3);
    }

    void leavesAnObjNamingItselfAsItsMaterialsUnread() {
        // `mtllib panel.obj` made Assimp read the OBJ as its own materials, and its "bump" line,
        // a map before any newmtl, crashed the MTL reader (found by fuzz_mesh). Both from a file
        // and from memory, after \r and \f line ends, and spelt through line continuations.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QByteArray text(
            "mtllib panel.obj\nmtl\\\nlib panel.obj\r  mtllib panel.obj\f"
            "mt\\\r\nl\\\nlib panel.obj\nbump cells.png\n"
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        QFile obj(dir.filePath(QStringLiteral("panel.obj")));
        QVERIFY(obj.open(QIODevice::WriteOnly));
        obj.write(text);
        obj.close();
        const MeshData fromFile = MeshLoader::load(obj.fileName());
        QVERIFY2(fromFile.ok(), qPrintable(fromFile.error));
        QCOMPARE(fromFile.positions.size(), 3);
        const MeshData fromMemory =
            MeshLoader::loadFromMemory(text, QStringLiteral("obj"), QStringLiteral("panel.obj"));
        QVERIFY2(fromMemory.ok(), qPrintable(fromMemory.error));
        QCOMPARE(fromMemory.positions.size(), 3);
    }

    void readsAListedFormatWithItsOwnReadersOnly() {
        // Broken JSON that is also an OBJ: Assimp asked its other readers once the glTF readers
        // refused it, and this ".gltf" showed as the triangle its OBJ lines make. A file named
        // .gltf, .glb, .obj or .stl is now that format or refused; the same bytes as .obj read.
        const QByteArray objLike("{ \"asset\": not JSON\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        const MeshData asGltf =
            MeshLoader::loadFromMemory(objLike, QStringLiteral("gltf"), QStringLiteral("body"));
        QVERIFY(!asGltf.ok());
        QVERIFY2(asGltf.error.contains(QStringLiteral("body")), qPrintable(asGltf.error));
        const MeshData asObj =
            MeshLoader::loadFromMemory(objLike, QStringLiteral("obj"), QStringLiteral("body"));
        QVERIFY2(asObj.ok(), qPrintable(asObj.error));
        QCOMPARE(asObj.positions.size(), 3);

        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QFile file(dir.filePath(QStringLiteral("not-a-gltf.GLTF")));
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(objLike);
        file.close();
        const MeshData fromDisk = MeshLoader::load(file.fileName());
        QVERIFY(!fromDisk.ok());
        QVERIFY2(fromDisk.error.contains(QStringLiteral("not-a-gltf.GLTF")),
                 qPrintable(fromDisk.error));
    }

    void refusesAnObjWithoutAFaceLine() {
        // Vertices and a line but no face: no triangles, said before Assimp reads the file.
        const QByteArray faceless("v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n# f 1 2 3 is a comment\n");
        const MeshData mesh =
            MeshLoader::loadFromMemory(faceless, QStringLiteral("obj"), QStringLiteral("wire"));
        QVERIFY(!mesh.ok());
        QVERIFY2(mesh.error.contains(QStringLiteral("wire")) &&
                     mesh.error.contains(QStringLiteral("no triangles")),
                 qPrintable(mesh.error));

        // From disk the file is scanned in 1 MB pieces: a face line after the first piece (and
        // after a CR LF) still counts, and a file without one is refused the same way.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QByteArray big;
        while (big.size() < 1536 * 1024) big += "# a long header comment, f not first\r\n";
        QFile withFace(dir.filePath(QStringLiteral("late-face.obj")));
        QVERIFY(withFace.open(QIODevice::WriteOnly));
        withFace.write(big + "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n");
        withFace.close();
        const MeshData late = MeshLoader::load(withFace.fileName());
        QVERIFY2(late.ok(), qPrintable(late.error));
        QCOMPARE(late.positions.size(), 3);
        QFile withoutFace(dir.filePath(QStringLiteral("no-face.obj")));
        QVERIFY(withoutFace.open(QIODevice::WriteOnly));
        withoutFace.write(big + faceless);
        withoutFace.close();
        const MeshData none = MeshLoader::load(withoutFace.fileName());
        QVERIFY(!none.ok());
        QVERIFY2(none.error.contains(QStringLiteral("no-face.obj")) &&
                     none.error.contains(QStringLiteral("no triangles")),
                 qPrintable(none.error));
    }

    void readsFromMemory() {
        QFile file(resource("spacecraft_bus.obj"));
        QVERIFY(file.open(QIODevice::ReadOnly));
        const MeshData mesh = MeshLoader::loadFromMemory(file.readAll(), QStringLiteral("obj"),
                                                         QStringLiteral("bus"));
        QVERIFY2(mesh.ok(), qPrintable(mesh.error));
        QCOMPARE(mesh.positions.size(), (12 + 4) * 3);
        const MeshData broken =
            MeshLoader::loadFromMemory(R"({"asset": {"version": "2.0"}, "meshes": [)",
                                       QStringLiteral("gltf"), QStringLiteral("broken-body"));
        QVERIFY(!broken.ok());
        QVERIFY2(broken.error.contains(QStringLiteral("broken-body")), qPrintable(broken.error));
        // A .glb whose JSON chunk claims 3.5 GB (its total length, 32, is true) is refused
        // before Assimp allocates it.
        // 12 bytes of header, 8 of chunk header, 12 of JSON: the 32 bytes the literal holds.
        const QByteArray glb("glTF\x02\0\0\0\x20\0\0\0\x44\x02\0\xd1JSON{}          ", 32);
        const MeshData huge =
            MeshLoader::loadFromMemory(glb, QStringLiteral("glb"), QStringLiteral("huge"));
        QVERIFY(!huge.ok());
        QVERIFY2(huge.error.contains(QStringLiteral("glb header")), qPrintable(huge.error));
    }
};

QTEST_GUILESS_MAIN(MeshLoaderTest)
#include "test_mesh_loader.moc"
