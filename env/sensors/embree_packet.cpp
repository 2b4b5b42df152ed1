#include "env/sensors/embree_packet.hpp"

namespace peacock::env {

EmbreePacket::EmbreePacket(const float origin[3], const float* dir_x, const float* dir_y,
                           const float* dir_z, int count, float t_far) {
  for (int i = 0; i < 16; ++i) {
    const bool active = i < count;
    valid[i] = active ? -1 : 0;
    rays.ray.org_x[i] = origin[0];
    rays.ray.org_y[i] = origin[1];
    rays.ray.org_z[i] = origin[2];
    rays.ray.dir_x[i] = active ? dir_x[i] : 1.0f;
    rays.ray.dir_y[i] = active ? dir_y[i] : 0.0f;
    rays.ray.dir_z[i] = active ? dir_z[i] : 0.0f;
    rays.ray.tnear[i] = 0.0f;
    rays.ray.tfar[i] = t_far;
    rays.ray.time[i] = 0.0f;
    rays.ray.mask[i] = 0xFFFFFFFFu;
    rays.ray.id[i] = static_cast<unsigned int>(i);
    rays.ray.flags[i] = 0;
    rays.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rays.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    rays.hit.u[i] = 0.0f;
    rays.hit.v[i] = 0.0f;
  }
}

}  // namespace peacock::env
