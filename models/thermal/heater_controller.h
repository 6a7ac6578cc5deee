#pragma once
// HeaterController: the bang-bang law of thesis Fig 6.54 for the heated bar. Two thermistors,
// each with a band and a latch (STS1 on sensor 1, STS2 on sensor 2): a latch opens above its
// upper limit and closes below its lower one, and holds in between. The heater is on when both
// latches are closed and the inhibit node is not above its limit (Fig 6.54 and the text of 6.12;
// an inhibit also switches a heater off, the safe reading of "shall not be turned on").
// Heater_Y_Power is what a network's heat load input takes (Thermal_U_Load_<name>).
//
// The defaults are Fig 6.54's thresholds read as degrees Celsius (the unit Table 6.9 and the text
// give), in kelvin. scenarios/thermal wires sensor 1 to T.25, sensor 2 to T.150 (Fig 6.54's two
// node names exchanged) and the inhibit to T.1, the node at the heater: docs/thermal.md says why.

#include <cstdint>

#include "kernel/model.h"

namespace leme::models::thermal {

class HeaterController : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void store(StateWriter& writer) const override { writer.write(lastSeenOn_); }
    void restore(StateReader& reader) override { reader.read(lastSeenOn_); }
    void step();  // entry point "Step"

  private:
    // Inputs, K
    double sensor1_ = 0.0;             // Heater_U_Sensor1 (T.25 in scenarios/thermal)
    double sensor2_ = 0.0;             // Heater_U_Sensor2 (T.150 in scenarios/thermal)
    double inhibitTemperature_ = 0.0;  // Heater_U_InhibitTemperature (T.1)
    // Parameters (Fig 6.54, °C + 273.15)
    double sensor1Upper_ = 633.15;  // Heater_P_Sensor1Upper, K (STS1_UB, 360 °C)
    double sensor1Lower_ = 628.15;  // Heater_P_Sensor1Lower, K (STS1_LB, 355 °C)
    double sensor2Upper_ = 588.30;  // Heater_P_Sensor2Upper, K (STS2_UB, 315.15 °C)
    double sensor2Lower_ = 583.30;  // Heater_P_Sensor2Lower, K (STS2_LB, 310.15 °C)
    double inhibitLimit_ = 658.15;  // Heater_P_InhibitLimit, K (385 °C)
    double power_ = 20.0;           // Heater_P_Power, W
    // Outputs
    bool sts1_ = true;           // Heater_Y_Sts1 (state): Fig 6.54 starts both latches closed
    bool sts2_ = true;           // Heater_Y_Sts2 (state)
    bool inhibited_ = false;     // Heater_Y_Inhibited
    bool on_ = false;            // Heater_Y_On (state)
    double heaterPower_ = 0.0;   // Heater_Y_Power, W
    std::int64_t switches_ = 0;  // Heater_Y_Switches (state)
    bool lastSeenOn_ = false;    // private: what readers saw of On at the last Step
};

}  // namespace leme::models::thermal
