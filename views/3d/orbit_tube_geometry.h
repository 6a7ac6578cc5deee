#pragma once
// The orbit as a tube (issue 8, Fig 5.17): a polyline in scene units (Earth radii) swept by a
// small ring, as lit triangles for TriangleMesh. Long trails are thinned to `maxSegments`
// (always keeping the newest point), so a rebuild stays well under a millisecond-scale budget
// whatever the trail's length.

#include <QList>
#include <QVector3D>

#include "views/3d/mesh_loader.h"

namespace leme::views {

MeshData orbitTube(const QList<QVector3D>& points, float radius, int sides = 6,
                   int maxSegments = 2000);

}  // namespace leme::views
