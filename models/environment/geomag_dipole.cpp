#include "models/environment/geomag_dipole.h"

#include <Eigen/Geometry>

#include "kernel/time_keeper.h"
#include "models/environment/astro_constants.h"
#include "models/environment/sidereal_time.h"

namespace leme::models {

void GeomagDP::publish(Publisher& p) {
    p.field("GeomagDP_U_Position_J", position_,
            {.unit = "m",
             .description = "spacecraft position from the Earth centre, J2000",
             .kind = FieldKind::Input});
    const auto coefficient = [&](const char* name, double& value, const char* description) {
        p.field(name, value,
                {.unit = "T",
                 .description = description,
                 .kind = FieldKind::Parameter,
                 .min = -1e-4,
                 .max = 1e-4});
    };
    coefficient("GeomagDP_P_G10", g10_, "Gauss coefficient g(1,0) at the coefficient epoch");
    coefficient("GeomagDP_P_G11", g11_, "Gauss coefficient g(1,1) at the coefficient epoch");
    coefficient("GeomagDP_P_H11", h11_, "Gauss coefficient h(1,1) at the coefficient epoch");
    const auto rate = [&](const char* name, double& value, const char* description) {
        p.field(name, value,
                {.unit = "T/year",
                 .description = description,
                 .kind = FieldKind::Parameter,
                 .min = -1e-6,
                 .max = 1e-6});
    };
    rate("GeomagDP_P_G10Rate", g10Rate_, "secular variation of g(1,0)");
    rate("GeomagDP_P_G11Rate", g11Rate_, "secular variation of g(1,1)");
    rate("GeomagDP_P_H11Rate", h11Rate_, "secular variation of h(1,1)");
    p.field("GeomagDP_P_CoefficientEpoch", coefficientEpoch_,
            {.unit = "year",
             .description = "decimal year the coefficients refer to",
             .kind = FieldKind::Parameter,
             .min = 1900.0,
             .max = 2100.0});
    p.field("GeomagDP_P_ReferenceRadius", referenceRadius_,
            {.unit = "m",
             .description = "reference radius of the expansion (IGRF 6371.2 km)",
             .kind = FieldKind::Parameter,
             .min = 1.0,
             .max = 1e8});
    p.field("GeomagDP_Y_Field_J", fieldJ2000_,
            {.unit = "T",
             .description = "magnetic field at the spacecraft, J2000",
             .kind = FieldKind::Output});
    p.field("GeomagDP_Y_Field_E", fieldEarth_,
            {.unit = "T",
             .description = "magnetic field at the spacecraft, Earth fixed",
             .kind = FieldKind::Output});
    p.field("GeomagDP_Y_Magnitude", magnitude_,
            {.unit = "T",
             .description = "magnitude of the field",
             .kind = FieldKind::Output,
             .min = 0.0});
    p.dependsOn("GeomagDP_Y_Field_E",
                {"GeomagDP_U_Position_J", "GeomagDP_P_G10", "GeomagDP_P_G11", "GeomagDP_P_H11",
                 "GeomagDP_P_G10Rate", "GeomagDP_P_G11Rate", "GeomagDP_P_H11Rate",
                 "GeomagDP_P_CoefficientEpoch", "GeomagDP_P_ReferenceRadius"});
    p.dependsOn("GeomagDP_Y_Field_J", {"GeomagDP_Y_Field_E"});
    p.dependsOn("GeomagDP_Y_Magnitude", {"GeomagDP_Y_Field_E"});
    p.entryPoint(
        "Step", [this] { step(); }, "dipole field at the current time and position");
}

void GeomagDP::step() {
    const double jdUtc = time().julianDateUtc();
    // Decimal year, from 2000-01-01T00:00 (JD 2451544.5) in Julian years: within a day of the
    // calendar's, far finer than the secular variation needs.
    const double year = 2000.0 + (jdUtc - (kJulianDateJ2000 - 0.5)) / kDaysPerJulianYear;
    const double elapsed = year - coefficientEpoch_;
    // The n = 1 potential V = a^3 (m . r) / r^3 with m = (g11, h11, g10) in Earth-fixed axes
    // (Z to the north pole, X to Greenwich); B = -grad V = a^3 (3 (m . r) r - r^2 m) / r^5.
    const Eigen::Vector3d m{g11_ + g11Rate_ * elapsed, h11_ + h11Rate_ * elapsed,
                            g10_ + g10Rate_ * elapsed};
    const Eigen::AngleAxisd earthRotation(greenwichMeanSiderealTime(jdUtc),
                                          Eigen::Vector3d::UnitZ());  // Earth fixed -> J2000
    const Eigen::Vector3d r = earthRotation.inverse() * position_;
    const double radius = r.norm();
    if (radius <= 0.0) {  // the dipole's centre: no field defined
        fieldEarth_.setZero();
    } else {
        const double a3 = referenceRadius_ * referenceRadius_ * referenceRadius_;
        fieldEarth_ = a3 * (3.0 * m.dot(r) * r - radius * radius * m) /
                      (radius * radius * radius * radius * radius);
    }
    // From the Earth-fixed field readers see, so forcing it moves both.
    const Eigen::Vector3d earthFixed = effective(fieldEarth_);
    fieldJ2000_ = earthRotation * earthFixed;
    magnitude_ = earthFixed.norm();
}

}  // namespace leme::models
