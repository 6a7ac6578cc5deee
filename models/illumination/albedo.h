#pragma once
// Albedo: sunlight reflected by the Earth onto the spacecraft, after Bhanderi (2005) as the thesis
// uses it (6.1.1, 6.11). The Earth is a latitude/longitude grid of cells (AlbedoGrid) with
// reflectivities from a table (ReflectivityTable). Two entry points, schedulable on their own
// tasks or threads (thesis 6.13): AlbedoMain marks the cells the Sun lights; AlbedoSC finds
// those the spacecraft sees and sums the irradiance they send it, in Albedo_P_Bands parts that
// threads share (the bits depend on the number of bands, never on the threads).
//
// The grid is Earth-fixed; the J2000 inputs are turned into it by precession to the mean equator
// of date (IAU 1976) and the Greenwich mean sidereal time (IAU 1982), both shared with
// models/environment. Nutation (< 0.005 deg) and polar motion are neglected, far below a cell. A
// change of resolution, table or k rebuilds the grid at the next entry point.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>

#include "kernel/inspection.h"
#include "kernel/model.h"
#include "models/illumination/albedo_grid.h"
#include "models/illumination/reflectivity_table.h"

namespace leme::models {

// Inspection topic "albedo-grid": the grid's cells (latitude rows × longitude columns) with
// "reflectivity", "sun_cosine" and "visibility" (bit 0: above the spacecraft's horizon; bit
// 1 + i: also in front of CSS i + 1's plane), as of the last entry point.
class Albedo : public Model, public Inspectable {
  public:
    enum class Table : std::int32_t { TomsMean, CeresAllSky, CeresClearSky, Uniform };

    explicit Albedo(std::string name);

    void publish(Publisher& publisher) override;
    void configure() override;
    void albedoMain();
    void albedoSC();  // all its parts, one after the other

    const AlbedoGrid& grid() const { return grid_; }
    bool inspect(const std::string& topic, InspectionTable& table) const override;
    // For the 3D view's layers (issue 8), as of the last entry point: the spacecraft and each
    // sensor's normal in the grid's Earth-fixed frame (zero for a sensor without a normal).
    Eigen::Vector3d spacecraftEarthFixed() const {
        return j2000ToEarthFixed_ * spacecraftPosition_;
    }
    Eigen::Vector3d sensorNormalEarthFixed(std::size_t sensor) const;
    static constexpr std::size_t kSensorCount = 8;

  private:
    struct BuiltWith {
        double latitudeResolution = 0.0;
        double longitudeResolution = 0.0;
        std::int32_t table = -1;
        double sigmaFactor = 0.0;
        double uniformReflectivity = 0.0;
        bool operator==(const BuiltWith&) const = default;
    };
    BuiltWith requested() const;
    void ensureGrid();
    const ReflectivityTable& table(Table which);
    Eigen::Vector3d toEarthFixed(const Eigen::Vector3d& inertial) const;
    Eigen::Vector3d toInertial(const Eigen::Vector3d& earthFixed) const;
    void beginAlbedoMain();
    void finishAlbedoMain();
    void beginAlbedoSC();
    void finishAlbedoSC();

    // Inputs
    Eigen::Vector3d sunPosition_{1.495978707e11, 0.0, 0.0};  // Albedo_U_SunPosition_J, m
    Eigen::Vector3d spacecraftPosition_{7.071e6, 0.0, 0.0};  // Albedo_U_SCPosition_J, m
    double sunIrradiance_ = 1361.0;                          // Albedo_U_SunIrradiance, W/m^2
    // Parameters
    double latitudeResolution_ = 0.017453292519943295;   // Albedo_P_LatResolution, rad (1 deg)
    double longitudeResolution_ = 0.087266462599716474;  // Albedo_P_LonResolution, rad (5 deg)
    std::int32_t table_ = static_cast<std::int32_t>(Table::TomsMean);  // Albedo_P_Table
    double sigmaFactor_ = 0.0;          // Albedo_P_SigmaFactor: TOMS mean + k sigma
    double uniformReflectivity_ = 0.3;  // Albedo_P_UniformReflectivity (Table = Uniform)
    std::int32_t bands_ = 1;            // Albedo_P_Bands: parts of AlbedoSC for threads
    // Outputs
    // Albedo_U_Attitude_J: body relative to J2000 (x,y,z,w), to turn the sensor normals.
    Eigen::Quaterniond attitude_{Eigen::Quaterniond::Identity()};
    // Albedo_U_SensorNormals_B: the eight CSS boresights (CSSAsbShadow.CSS_Y_Boresights_B).
    std::array<double, 24> sensorNormals_{};
    std::array<double, 8> sensorIrradiance_{};  // Albedo_Y_SensorIrradiance, W/m^2
    double irradiance_ = 0.0;                   // Albedo_Y_Irradiance, W/m^2
    Eigen::Vector3d vector_{0.0, 0.0, 0.0};     // Albedo_Y_Vector_J, W/m^2
    std::int32_t cellCount_ = 0;                // Albedo_Y_CellCount
    std::int32_t litCount_ = 0;                 // Albedo_Y_LitCells
    std::int32_t seenCount_ = 0;                // Albedo_Y_SeenCells

    AlbedoGrid grid_;
    BuiltWith built_;
    bool litCurrent_ = false;  // the grid's lit cells belong to the current grid
    Eigen::Matrix3d j2000ToEarthFixed_ = Eigen::Matrix3d::Identity();
    std::optional<ReflectivityTable> tomsMean_, tomsDeviation_, ceresAllSky_, ceresClearSky_;
    std::optional<ReflectivityTable> tomsCombined_;
    double tomsCombinedFactor_ = 0.0;
};

}  // namespace leme::models
