#pragma once
// Eclipse: whether the spacecraft is in the Earth's umbral cone (Longo & Rickman 1995), and the
// fraction of the Sun's disc the Earth hides (0 lit .. 1 umbra), from the Sun's and the
// spacecraft's positions.

#include <Eigen/Core>

#include "kernel/model.h"
#include "models/environment/astro_constants.h"

namespace leme::models {

class Eclipse : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void initialise() override { step(); }
    void step();  // entry point "Step"

  private:
    Eigen::Vector3d sunPosition_{kAstronomicalUnit, 0.0, 0.0};  // Eclipse_U_SunPosition_J, m
    Eigen::Vector3d position_{0.0, 0.0, 0.0};      // Eclipse_U_Position_J, m (zero until linked)
    double earthRadius_ = kEarthEquatorialRadius;  // Eclipse_P_EarthRadius, m
    double sunRadius_ = kSunRadius;                // Eclipse_P_SunRadius, m
    bool status_ = false;                          // Eclipse_Y_Status: in umbra
    bool penumbra_ = false;                        // Eclipse_Y_Penumbra: partly shadowed
    double shadowFraction_ = 0.0;                  // Eclipse_Y_ShadowFraction, 0..1
    const Field* statusField_ = nullptr;
};

}  // namespace leme::models
