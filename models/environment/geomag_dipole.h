#pragma once
// GeomagDP: the geomagnetic field as the IGRF's first-degree (dipole) terms, at the spacecraft
// position, in J2000. Coefficients are IGRF-12 (Thebault et al. 2015, Earth Planets Space 67:79)
// at 2015.0 with their 2015-2020 secular variation, applied linearly to the epoch (IGRF-12 is
// definitive only to 2015 and predictive to 2020; further out the extrapolation is a guess).
// ECEF <-> J2000 turns about the pole by GMST (IAU 1982, UT1 = UTC); precession, nutation and
// polar motion are left out: they tilt the pole by under 0.4 degrees between 2000 and 2030,
// well inside the error of a dipole model (the real field departs from it by ~10 %).

#include <Eigen/Core>

#include "kernel/model.h"

namespace leme::models {

class GeomagDP : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void initialise() override { step(); }
    void step();  // entry point "Step": the field at time().julianDateUtc()

  private:
    Eigen::Vector3d position_{7078137.0, 0.0, 0.0};  // GeomagDP_U_Position_J, m
    // IGRF-12, epoch 2015.0, in tesla (the tables are in nT).
    double g10_ = -29442.0e-9;                   // GeomagDP_P_G10, T
    double g11_ = -1501.0e-9;                    // GeomagDP_P_G11, T
    double h11_ = 4797.1e-9;                     // GeomagDP_P_H11, T
    double g10Rate_ = 10.3e-9;                   // GeomagDP_P_G10Rate, T/year
    double g11Rate_ = 18.1e-9;                   // GeomagDP_P_G11Rate, T/year
    double h11Rate_ = -26.6e-9;                  // GeomagDP_P_H11Rate, T/year
    double coefficientEpoch_ = 2015.0;           // GeomagDP_P_CoefficientEpoch, year
    double referenceRadius_ = 6371200.0;         // GeomagDP_P_ReferenceRadius, m (IGRF's a)
    Eigen::Vector3d fieldJ2000_{0.0, 0.0, 0.0};  // GeomagDP_Y_Field_J, T
    Eigen::Vector3d fieldEarth_{0.0, 0.0, 0.0};  // GeomagDP_Y_Field_E, T, Earth fixed
    double magnitude_ = 0.0;                     // GeomagDP_Y_Magnitude, T
};

}  // namespace leme::models
