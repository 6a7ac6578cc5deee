#pragma once
// Sun: the Sun's geocentric position in J2000 at the current epoch time, by the Astronomical
// Almanac's low-precision algorithm (Michalsky 1988) precessed from of-date to J2000.

#include <Eigen/Core>

#include "kernel/model.h"

namespace leme::models {

class Sun : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void initialise() override { step(); }
    void step();  // entry point "Step": the Sun at time().julianDateTt()

  private:
    Eigen::Vector3d position_{0.0, 0.0, 0.0};   // Sun_Y_Position_J, m, J2000, Earth centred
    Eigen::Vector3d direction_{1.0, 0.0, 0.0};  // Sun_Y_Direction_J, unit, J2000
    double distance_ = 0.0;                     // Sun_Y_Distance, m
    double distanceAu_ = 0.0;                   // Sun_Y_DistanceAu, AU
};

}  // namespace leme::models
