#pragma once

#include <embree3/rtcore.h>

namespace peacock::env {

/// A coherent packet of up to 16 rays from one origin over [0, t_far], as rtcIntersect16 takes
/// it: ray i (id i) has direction (dir_x[i], dir_y[i], dir_z[i]) for i < count; the lanes past
/// count are invalid (valid[i] = 0) but initialised. No hit yet (geomID invalid).
struct EmbreePacket {
  alignas(64) RTCRayHit16 rays;
  alignas(64) int valid[16];

  EmbreePacket(const float origin[3], const float* dir_x, const float* dir_y, const float* dir_z,
               int count, float t_far);
  bool hit(int i) const { return rays.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID; }
};

}  // namespace peacock::env
