#include "env/sensors/embree_packet.hpp"

#include <gtest/gtest.h>

namespace peacock::env {
namespace {

TEST(EmbreePacket, ActiveLanesCarryTheRaysAndTheRestAreInvalid) {
  const float origin[3] = {1.0f, 2.0f, 3.0f};
  const float dx[3] = {1.0f, 0.0f, 0.5f};
  const float dy[3] = {0.0f, 1.0f, 0.5f};
  const float dz[3] = {0.0f, 0.0f, 0.7f};
  const EmbreePacket p(origin, dx, dy, dz, 3, 15.0f);
  for (int i = 0; i < 16; ++i) {
    EXPECT_EQ(p.valid[i], i < 3 ? -1 : 0) << i;
    EXPECT_EQ(p.rays.ray.id[i], static_cast<unsigned int>(i));
    EXPECT_EQ(p.rays.ray.org_z[i], 3.0f);
    EXPECT_EQ(p.rays.ray.tfar[i], 15.0f);
    EXPECT_FALSE(p.hit(i));
  }
  EXPECT_EQ(p.rays.ray.dir_x[2], 0.5f);
  EXPECT_EQ(p.rays.ray.dir_z[2], 0.7f);
  EXPECT_EQ(p.rays.ray.dir_x[7], 1.0f);  // an invalid lane still has a unit direction
}

}  // namespace
}  // namespace peacock::env
