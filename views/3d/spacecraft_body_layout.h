#pragma once
// Where things sit on the baseline spacecraft, body frame, metres. Mirrors the conventions of
// models/illumination/css_assembly_shadow.h and solar_panel_geometry.h, so the picture agrees with
// the shadows the model computes without the views linking the models.

#include <QVector3D>
#include <array>

namespace leme::views::body_layout {

inline constexpr float kPlatformSide = 1.0f;  // cube [-0.5, 0.5]^3
inline constexpr float kPayloadSide = 0.6f;   // cube on the +Z face
inline constexpr float kPayloadCentreZ = 0.5f * kPlatformSide + 0.5f * kPayloadSide;
inline constexpr std::size_t kSensorCount = 8;
inline constexpr std::size_t kPanelCount = 2;

// CSS1..CSS8 at the platform vertices: (+X+Y+Z), (+X+Y-Z), (+X-Y+Z), (+X-Y-Z), then -X likewise.
inline QVector3D sensorVertexSigns(std::size_t index) {
    const float x = index < 4 ? 1.0f : -1.0f;
    const float y = (index % 4) < 2 ? 1.0f : -1.0f;
    const float z = index % 2 == 0 ? 1.0f : -1.0f;
    return {x, y, z};
}
inline QVector3D sensorPosition(std::size_t index) {
    return 0.5f * kPlatformSide * sensorVertexSigns(index);
}
inline QVector3D sensorBoresight(std::size_t index) {
    return sensorVertexSigns(index).normalized();
}
// Azimuth 0 along the projection of body +Z (-Z for the -Z sensors) on the sensor plane.
inline QVector3D sensorAzimuthReference(std::size_t index) {
    return {0.0f, 0.0f, sensorVertexSigns(index).z()};
}

}  // namespace leme::views::body_layout
