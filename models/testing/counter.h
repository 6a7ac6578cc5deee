#pragma once
// Counts its steps, with a field of every remaining type (int32, int64, bool, enum, array), so
// tests and the CLI exercise each one.

#include <array>
#include <cstdint>

#include "kernel/model.h"

namespace leme::models {

class Counter : public Model {
public:
    using Model::Model;

    enum Mode : std::int32_t { Up = 0, Down = 1, Paused = 2 };

    void publish(Publisher& publisher) override;
    void step();

private:
    std::int32_t mode_ = Up;                                  // Cnt_P_Mode
    std::int32_t increment_ = 1;                              // Cnt_P_Increment
    std::int64_t count_ = 0;                                  // Cnt_Y_Count
    bool even_ = true;                                        // Cnt_Y_Even
    std::array<double, 4> weights_{0.25, 0.25, 0.25, 0.25};  // Cnt_P_Weights
    double weightedCount_ = 0.0;                              // Cnt_Y_Weighted
};

}  // namespace leme::models
