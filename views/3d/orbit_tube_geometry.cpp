#include "views/3d/orbit_tube_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace leme::views {

MeshData orbitTube(const QList<QVector3D>& points, float radius, int sides, int maxSegments) {
    MeshData tube;
    QList<QVector3D> path;
    const qsizetype stride =
        std::max<qsizetype>(1, (points.size() + maxSegments - 1) / maxSegments);
    for (qsizetype i = 0; i < points.size(); i += stride) {
        if (path.isEmpty() || (points[i] - path.back()).lengthSquared() > 1e-12f) path << points[i];
    }
    if (!points.isEmpty() && path.back() != points.back()) path << points.back();
    if (path.size() < 2 || sides < 3) return tube;

    // A ring around each point, across the local tangent. The second axis is the orbit normal
    // (tangent x radial), stable along an Earth orbit; a radial tangent falls back to any normal.
    QList<QList<QVector3D>> rings;
    QList<QList<QVector3D>> ringNormals;
    rings.reserve(path.size());
    for (qsizetype i = 0; i < path.size(); ++i) {
        const QVector3D previous = path[std::max<qsizetype>(0, i - 1)];
        const QVector3D next = path[std::min(path.size() - 1, i + 1)];
        const QVector3D tangent = (next - previous).normalized();
        QVector3D across = QVector3D::crossProduct(tangent, path[i]);
        if (across.lengthSquared() < 1e-10f)
            across = QVector3D::crossProduct(tangent, QVector3D(0.0f, 0.0f, 1.0f));
        if (across.lengthSquared() < 1e-10f)
            across = QVector3D::crossProduct(tangent, QVector3D(1.0f, 0.0f, 0.0f));
        across.normalize();
        const QVector3D outward = QVector3D::crossProduct(across, tangent).normalized();
        QList<QVector3D> ring, normals;
        for (int k = 0; k < sides; ++k) {
            const double angle = 2.0 * std::numbers::pi * k / sides;
            const QVector3D n = static_cast<float>(std::cos(angle)) * outward +
                                static_cast<float>(std::sin(angle)) * across;
            ring << path[i] + radius * n;
            normals << n;
        }
        rings << ring;
        ringNormals << normals;
    }
    tube.positions.reserve((path.size() - 1) * sides * 6);
    tube.normals.reserve(tube.positions.capacity());
    for (qsizetype i = 0; i + 1 < rings.size(); ++i) {
        for (int k = 0; k < sides; ++k) {
            const int l = (k + 1) % sides;
            const auto put = [&](qsizetype ring, int corner) {
                tube.positions << rings[ring][corner];
                tube.normals << ringNormals[ring][corner];
            };
            put(i, k), put(i + 1, k), put(i + 1, l);
            put(i, k), put(i + 1, l), put(i, l);
        }
    }
    return tube;
}

}  // namespace leme::views
