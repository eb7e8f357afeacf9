#include "scenes/cannon.hpp"
#include <gtest/gtest.h>
TEST(Cannon, Placeholder) { EXPECT_GT(odesim::Cannon({}).muzzle_speed_mps(), 0.0); }
