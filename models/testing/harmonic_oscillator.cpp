#include "models/testing/harmonic_oscillator.h"

#include <cmath>

#include "kernel/time_keeper.h"

namespace leme::models {

void HarmonicOscillator::publish(Publisher& p) {
    p.field("Osc_P_Stiffness", stiffness_,
            {.unit = "N/m", .description = "spring stiffness k", .kind = FieldKind::Parameter,
             .min = 1e-12});
    p.field("Osc_P_Mass", mass_,
            {.unit = "kg", .description = "mass m", .kind = FieldKind::Parameter, .min = 1e-12});
    p.field("Osc_U_Force", force_,
            {.unit = "N", .description = "external force, held over each step",
             .kind = FieldKind::Input});
    p.field("Osc_Y_Position", position_,
            {.unit = "m", .description = "position x", .kind = FieldKind::Output, .state = true});
    p.field("Osc_Y_Velocity", velocity_,
            {.unit = "m/s", .description = "velocity", .kind = FieldKind::Output, .state = true});
    p.field("Osc_Y_Energy", energy_,
            {.unit = "J", .description = "kinetic plus spring energy", .kind = FieldKind::Output});
    p.dependsOn("Osc_Y_Position", {"Osc_U_Force", "Osc_P_Stiffness", "Osc_P_Mass"});
    p.dependsOn("Osc_Y_Velocity", {"Osc_U_Force", "Osc_P_Stiffness", "Osc_P_Mass"});
    p.dependsOn("Osc_Y_Energy",
                {"Osc_Y_Position", "Osc_Y_Velocity", "Osc_P_Mass", "Osc_P_Stiffness"});
    p.entryPoint("Step", [this] { step(); }, "propagate the state to the current time");
}

void HarmonicOscillator::initialise() {
    lastTime_ = time().simulationTime();
    updateEnergy();
}

// From the state readers see: the state itself moves on from the model's memory.
void HarmonicOscillator::updateEnergy() {
    const double x = effective(position_);
    const double v = effective(velocity_);
    energy_ = 0.5 * mass_ * v * v + 0.5 * stiffness_ * x * x;
}

void HarmonicOscillator::step() {
    const Nanoseconds now = time().simulationTime();
    const double dt = nanosecondsToSeconds(now - lastTime_);
    lastTime_ = now;
    // About the equilibrium F/k the motion is a rotation at omega = sqrt(k/m).
    const double omega = std::sqrt(stiffness_ / mass_);
    const double equilibrium = force_ / stiffness_;
    const double x = position_ - equilibrium;
    const double c = std::cos(omega * dt);
    const double s = std::sin(omega * dt);
    position_ = equilibrium + x * c + velocity_ / omega * s;
    velocity_ = -x * omega * s + velocity_ * c;
    updateEnergy();
}

}  // namespace leme::models
