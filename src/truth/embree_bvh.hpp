// The micro-mesh in an Embree 3 BVH: one device, one scene, one triangle geometry over the
// micro-mesh's own buffers (shared, not copied). Every Embree call here is checked, and an error
// becomes a parallax::Error with Embree's message (embree/embree_device.hpp).
#pragma once

#include <cstdint>

#include <embree3/rtcore.h>

#include "embree/embree_device.hpp"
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
    std::int64_t memory_bytes() const { return device_.memory_bytes(); }

  private:
    EmbreeDevice device_{"truth"};
    RTCScene scene_ = nullptr;
};

}  // namespace parallax
