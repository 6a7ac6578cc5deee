// The environment types are registered under the names scenarios use (issue 3).

#include <gtest/gtest.h>

#include "kernel/model.h"
#include "kernel/model_registry.h"
#include "models/register_models.h"

namespace leme::models {

TEST(EnvironmentRegistry, RegistersEveryTypeByName) {
    ModelRegistry registry;
    registerEnvironmentModels(registry);
    for (const char* type :
         {"Sun", "Eclipse", "SunIrradiance", "GeomagDP", "FrameRotation", "MGM", "Monitor"}) {
        ASSERT_TRUE(registry.contains(type)) << type;
        EXPECT_NE(registry.create(type, "X"), nullptr) << type;
    }
}

}  // namespace leme::models
