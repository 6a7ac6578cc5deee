#include "models/illumination/albedo.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "kernel/time_keeper.h"
#include "models/environment/precession.h"
#include "models/environment/sidereal_time.h"

namespace leme::models {

namespace {
constexpr double kDegree = std::numbers::pi / 180.0;

ReflectivityTable loadFineToms(const std::string& path) {
    return loadTomsTable(path, kTomsFineOrder);
}

std::size_t cellsAcross(double span, double resolution) {
    return static_cast<std::size_t>(std::max(1.0, std::round(span / resolution)));
}
}  // namespace

Albedo::Albedo(std::string name) : Model(std::move(name)) {
    // The CSS boresights of the baseline body (CSS1 +X+Y+Z ... CSS8 -X-Y-Z), until linked.
    const double k = 1.0 / std::sqrt(3.0);
    for (std::size_t i = 0; i < 8; ++i) {
        sensorNormals_[3 * i] = (i & 4) ? -k : k;
        sensorNormals_[3 * i + 1] = (i & 2) ? -k : k;
        sensorNormals_[3 * i + 2] = (i & 1) ? -k : k;
    }
}

void Albedo::publish(Publisher& p) {
    p.field("Albedo_U_SunPosition_J", sunPosition_,
            {.unit = "m",
             .description = "Sun position from the Earth's centre, J2000",
             .kind = FieldKind::Input});
    p.field("Albedo_U_SCPosition_J", spacecraftPosition_,
            {.unit = "m",
             .description = "spacecraft position from the Earth's centre, J2000",
             .kind = FieldKind::Input});
    p.field("Albedo_U_SunIrradiance", sunIrradiance_,
            {.unit = "W/m^2",
             .description = "solar irradiance at the Earth (not eclipse-gated: the Earth is lit "
                            "even when the spacecraft is in its shadow)",
             .kind = FieldKind::Input,
             .min = 0.0});
    p.field("Albedo_P_LatResolution", latitudeResolution_,
            {.unit = "rad",
             .description = "cell size in latitude (rounded to divide 180 deg)",
             .kind = FieldKind::Parameter,
             .min = 0.25 * kDegree,
             .max = 90.0 * kDegree});
    p.field("Albedo_P_LonResolution", longitudeResolution_,
            {.unit = "rad",
             .description = "cell size in longitude (rounded to divide 360 deg)",
             .kind = FieldKind::Parameter,
             .min = 0.25 * kDegree,
             .max = 180.0 * kDegree});
    p.enumeration("Albedo_P_Table", table_,
                  {.description = "reflectivity table: TOMS mean (+ k sigma), CERES 2018 all-sky "
                                  "or clear-sky, or one uniform value",
                   .kind = FieldKind::Parameter,
                   .enumNames = {"TomsMean", "CeresAllSky", "CeresClearSky", "Uniform"}});
    p.field("Albedo_P_SigmaFactor", sigmaFactor_,
            {.description = "k in TOMS mean + k * standard deviation (thesis scenario 9)",
             .kind = FieldKind::Parameter,
             .min = -5.0,
             .max = 5.0});
    p.field(
        "Albedo_P_Bands", bands_,
        {.description = "parts AlbedoMain and AlbedoSC split the grid into, for threads to share "
                        "(thesis 6.13); the sums change in the last bits with it, never "
                        "with the threads",
         .kind = FieldKind::Parameter,
         .min = 1,
         .max = 64});
    p.field("Albedo_P_UniformReflectivity", uniformReflectivity_,
            {.description = "reflectivity of every cell when the table is Uniform",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 1.0});
    p.field("Albedo_U_Attitude_J", attitude_,
            {.description = "attitude, body relative to J2000 (x,y,z,w), for the sensor normals",
             .kind = FieldKind::Input});
    p.array("Albedo_U_SensorNormals_B", std::span<double>(sensorNormals_),
            {.description = "outward normals of the eight CSS, body frame, x,y,z each "
                            "(CSSAsbShadow.CSS_Y_Boresights_B)",
             .kind = FieldKind::Input,
             .min = -1.0,
             .max = 1.0});
    p.array("Albedo_Y_SensorIrradiance", std::span<double>(sensorIrradiance_),
            {.unit = "W/m^2",
             .description = "albedo on each CSS's plane from the lit cells in front of it "
                            "(CSS1..CSS8)",
             .kind = FieldKind::Output});
    p.field("Albedo_Y_Irradiance", irradiance_,
            {.unit = "W/m^2",
             .description = "sum over the lit cells seen of their irradiance",
             .kind = FieldKind::Output});
    p.field("Albedo_Y_Vector_J", vector_,
            {.unit = "W/m^2",
             .description = "J2000; sum of irradiance times the unit vector spacecraft -> cell: a "
                            "plate of normal n that sees all those cells receives n . vector",
             .kind = FieldKind::Output});
    p.field("Albedo_Y_CellCount", cellCount_,
            {.description = "cells in the grid", .kind = FieldKind::Output});
    p.field("Albedo_Y_LitCells", litCount_,
            {.description = "cells lit by the Sun (AlbedoMain)", .kind = FieldKind::Output});
    p.field("Albedo_Y_SeenCells", seenCount_,
            {.description = "lit cells seen from the spacecraft (AlbedoSC)",
             .kind = FieldKind::Output});
    // From the inputs and the grid; no output is computed from another.
    const std::vector<std::string> grid = {"Albedo_P_LatResolution", "Albedo_P_LonResolution"};
    std::vector<std::string> lit = grid;
    lit.push_back("Albedo_U_SunPosition_J");
    std::vector<std::string> seen = lit;
    seen.push_back("Albedo_U_SCPosition_J");
    std::vector<std::string> reflected = seen;
    reflected.insert(reflected.end(), {"Albedo_U_SunIrradiance", "Albedo_P_Table",
                                       "Albedo_P_SigmaFactor", "Albedo_P_UniformReflectivity"});
    std::vector<std::string> sensors = reflected;
    sensors.insert(sensors.end(), {"Albedo_U_Attitude_J", "Albedo_U_SensorNormals_B"});
    p.dependsOn("Albedo_Y_CellCount", grid);
    p.dependsOn("Albedo_Y_LitCells", lit);
    p.dependsOn("Albedo_Y_SeenCells", seen);
    p.dependsOn("Albedo_Y_Irradiance", reflected);
    p.dependsOn("Albedo_Y_Vector_J", reflected);
    p.dependsOn("Albedo_Y_SensorIrradiance", sensors);
    p.entryPoint(
        "AlbedoMain", [this] { beginAlbedoMain(); }, [this] { return grid_.markLitParts(); },
        [this](std::size_t part) { grid_.markLitPart(part); }, [this] { finishAlbedoMain(); },
        "mark the cells the Sun lights");
    p.entryPoint(
        "AlbedoSC", [this] { beginAlbedoSC(); }, [this] { return grid_.bandCount(); },
        [this](std::size_t band) { grid_.reflectBand(band); }, [this] { finishAlbedoSC(); },
        "find the lit cells the spacecraft sees and the irradiance they send it");
}

void Albedo::configure() { ensureGrid(); }  // a bad table is reported at load time

Albedo::BuiltWith Albedo::requested() const {
    return {latitudeResolution_, longitudeResolution_, table_, sigmaFactor_, uniformReflectivity_};
}

const ReflectivityTable& Albedo::table(Table which) {
    const std::string dir = defaultResourceDirectory() + "/albedo/";
    auto load = [](std::optional<ReflectivityTable>& slot, auto loader,
                   const std::string& file) -> const ReflectivityTable& {
        if (!slot) slot = loader(file);
        return *slot;
    };
    switch (which) {
        case Table::CeresAllSky:
            return load(ceresAllSky_, loadCeresTable, dir + "Earth_ALB_2018_CERES_All_1x1.csv");
        case Table::CeresClearSky:
            return load(ceresClearSky_, loadCeresTable, dir + "Earth_ALB_2018_CERES_Clear_1x1.csv");
        default: {
            const auto& mean =
                load(tomsMean_, loadFineToms, dir + "earthReflectivityMean_1p25x1.dat");
            if (sigmaFactor_ == 0.0) return mean;
            const auto& deviation =
                load(tomsDeviation_, loadFineToms, dir + "earthReflectivityStd_1p25x1.dat");
            if (!tomsCombined_ || tomsCombinedFactor_ != sigmaFactor_) {
                tomsCombined_ = combineMeanAndDeviation(mean, deviation, sigmaFactor_);
                tomsCombinedFactor_ = sigmaFactor_;
            }
            return *tomsCombined_;
        }
    }
}

void Albedo::ensureGrid() {
    const BuiltWith wanted = requested();
    if (wanted == built_) return;
    const std::size_t rows = cellsAcross(std::numbers::pi, latitudeResolution_);
    const std::size_t columns = cellsAcross(2.0 * std::numbers::pi, longitudeResolution_);
    const auto which = static_cast<Table>(table_);
    if (which == Table::Uniform) {
        const double rho = uniformReflectivity_;
        grid_.build(rows, columns, [rho](double, double, double, double) { return rho; });
    } else {
        const ReflectivityTable& source = table(which);
        grid_.build(rows, columns, [&source](double lat0, double lat1, double lon0, double lon1) {
            return source.boxMean(lat0, lat1, lon0, lon1);
        });
    }
    built_ = wanted;
    litCurrent_ = false;
    cellCount_ = static_cast<std::int32_t>(grid_.size());
}

Eigen::Vector3d Albedo::toEarthFixed(const Eigen::Vector3d& inertial) const {
    return j2000ToEarthFixed_ * inertial;
}

Eigen::Vector3d Albedo::toInertial(const Eigen::Vector3d& earthFixed) const {
    return j2000ToEarthFixed_.transpose() * earthFixed;
}

void Albedo::albedoMain() {
    beginAlbedoMain();
    for (std::size_t part = 0; part < grid_.markLitParts(); ++part) grid_.markLitPart(part);
    finishAlbedoMain();
}

void Albedo::beginAlbedoMain() {
    ensureGrid();
    const double gmst = greenwichMeanSiderealTime(time().julianDateUtc());
    const Eigen::Matrix3d ofDateToEarthFixed =
        Eigen::AngleAxisd(-gmst, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    j2000ToEarthFixed_ = ofDateToEarthFixed * precessionJ2000ToOfDate(time().julianDateTt());
    const double sunDistance = sunPosition_.norm();
    const auto parts = static_cast<std::size_t>(std::max(bands_, 1));
    if (sunDistance > 0.0) {
        grid_.beginMarkLit(toEarthFixed(sunPosition_ / sunDistance), parts);
    } else {
        grid_.beginMarkLit(Eigen::Vector3d::Zero(), parts);  // no Sun: nothing lit
    }
}

void Albedo::finishAlbedoMain() {
    grid_.finishMarkLit();
    litCurrent_ = true;
    litCount_ = static_cast<std::int32_t>(grid_.litCount());
}

void Albedo::albedoSC() {
    beginAlbedoSC();
    for (std::size_t band = 0; band < grid_.bandCount(); ++band) grid_.reflectBand(band);
    finishAlbedoSC();
}

void Albedo::beginAlbedoSC() {
    ensureGrid();
    if (!litCurrent_) albedoMain();  // the grid was rebuilt since AlbedoMain last ran
    const Eigen::Matrix3d bodyToEarthFixed =
        j2000ToEarthFixed_ * attitude_.normalized().toRotationMatrix();
    AlbedoGrid::SensorNormals normals;
    for (std::size_t i = 0; i < normals.size(); ++i) {
        Eigen::Vector3d n(sensorNormals_[3 * i], sensorNormals_[3 * i + 1],
                          sensorNormals_[3 * i + 2]);
        const double length = n.norm();
        // A sensor without a normal sees nothing (a zero normal faces no cell).
        normals[i] =
            length > 0.0 ? Eigen::Vector3d(bodyToEarthFixed * n / length) : Eigen::Vector3d::Zero();
    }
    grid_.beginReflect(toEarthFixed(spacecraftPosition_), sunIrradiance_, normals,
                       static_cast<std::size_t>(std::max(bands_, 1)));
}

void Albedo::finishAlbedoSC() {
    const auto reflection = grid_.finishReflect();
    irradiance_ = reflection.irradiance;
    vector_ = toInertial(reflection.vector);
    seenCount_ = static_cast<std::int32_t>(reflection.seenCount);
    for (std::size_t i = 0; i < sensorIrradiance_.size(); ++i) {
        sensorIrradiance_[i] = reflection.sensors[i];
    }
}

Eigen::Vector3d Albedo::sensorNormalEarthFixed(std::size_t sensor) const {
    if (sensor >= kSensorCount) return Eigen::Vector3d::Zero();
    const Eigen::Vector3d n(sensorNormals_[3 * sensor], sensorNormals_[3 * sensor + 1],
                            sensorNormals_[3 * sensor + 2]);
    if (n.norm() <= 0.0) return Eigen::Vector3d::Zero();
    return j2000ToEarthFixed_ * attitude_.normalized().toRotationMatrix() * n.normalized();
}

bool Albedo::inspect(const std::string& topic, InspectionTable& table) const {
    if (topic != "albedo-grid" || grid_.size() == 0) return false;
    table.rows = grid_.latitudeCount();
    table.columns = grid_.longitudeCount();
    table.names = {"reflectivity", "sun_cosine", "visibility"};
    table.quantities.assign(3, std::vector<double>(grid_.size()));
    const Eigen::Vector3d spacecraft = spacecraftEarthFixed();
    std::array<Eigen::Vector3d, kSensorCount> normals;
    for (std::size_t i = 0; i < normals.size(); ++i) normals[i] = sensorNormalEarthFixed(i);
    for (std::size_t cell = 0; cell < grid_.size(); ++cell) {
        table.quantities[0][cell] = grid_.reflectivity(cell);
        table.quantities[1][cell] = grid_.sunCosine(cell);
        // A cell at R n is above the spacecraft's horizon when n . (s - R n) > 0; a sensor sees
        // it when it also lies in front of the sensor's plane (as AlbedoGrid::planeIrradiance).
        const Eigen::Vector3d& n = grid_.normal(cell);
        const Eigen::Vector3d toCell = AlbedoGrid::kEarthRadius * n - spacecraft;
        unsigned flags = 0;
        if (-n.dot(toCell) > 0.0) {
            flags = 1;
            for (std::size_t i = 0; i < normals.size(); ++i) {
                if (normals[i].dot(toCell) > 0.0) flags |= 1u << (1 + i);
            }
        }
        table.quantities[2][cell] = flags;
    }
    return true;
}

}  // namespace leme::models
