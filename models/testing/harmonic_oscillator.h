#pragma once
// A mass on a spring, m x'' = -k x + F, propagated exactly (closed form for a force held
// constant over each step), so tests can compare to the analytic solution and to energy
// conservation. The kernel's own test model; the spacecraft models come in models/.

#include "kernel/model.h"
#include "kernel/sim_time.h"

namespace leme::models {

class HarmonicOscillator : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void initialise() override;
    void store(StateWriter& writer) const override { writer.write(lastTime_); }
    void restore(StateReader& reader) override { reader.read(lastTime_); }
    void step();  // entry point "Step": brings the state to the current simulation time

  private:
    void updateEnergy();

    double stiffness_ = 1.0;  // Osc_P_Stiffness, N/m
    double mass_ = 1.0;       // Osc_P_Mass, kg
    double force_ = 0.0;      // Osc_U_Force, N
    double position_ = 1.0;   // Osc_Y_Position, m
    double velocity_ = 0.0;   // Osc_Y_Velocity, m/s
    double energy_ = 0.0;     // Osc_Y_Energy, J (kinetic + spring)
    Nanoseconds lastTime_ = 0;
};

}  // namespace leme::models
