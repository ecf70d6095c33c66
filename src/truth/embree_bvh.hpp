// The micro-mesh in an Embree 3 BVH: one device, one scene, one triangle geometry over the
// micro-mesh's own buffers (shared, not copied). Embree reports errors through a callback; every
// call here is checked, and an error becomes a parallax::Error with Embree's message.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include <embree3/rtcore.h>

#include "truth/micro_mesh.hpp"

namespace parallax {

// A ray from `origin` along `direction` over [tnear, infinity), with no hit yet: what
// rtcIntersect1 takes.
RTCRayHit make_ray_hit(glm::vec3 origin, glm::vec3 direction, float tnear);
// Intersects `ray` with `scene`; false on a miss.
bool intersect(RTCScene scene, RTCRayHit& ray);

class EmbreeBvh {
  public:
    // `mesh` must outlive this: Embree reads its buffers in place.
    explicit EmbreeBvh(const MicroMesh& mesh);
    ~EmbreeBvh();
    EmbreeBvh(const EmbreeBvh&) = delete;
    EmbreeBvh& operator=(const EmbreeBvh&) = delete;

    RTCScene scene() const { return scene_; }
    // What Embree has allocated (BVH nodes and leaves, in blocks it reserves ahead: an upper
    // bound of what is resident), bytes.
    std::int64_t memory_bytes() const { return embree_bytes_.load(); }

  private:
    // Throws parallax::Error if the device recorded an error since the last check.
    void check(const char* what) const;

    static void on_error(void* self, RTCError code, const char* message);
    static bool on_memory(void* self, ssize_t bytes, bool post);

    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
    std::string last_error_;  // written by on_error on the thread that made the failing call
    std::atomic<std::int64_t> embree_bytes_{0};
};

}  // namespace parallax
