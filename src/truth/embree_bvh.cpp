#include "truth/embree_bvh.hpp"

#include <limits>

namespace parallax {
namespace {

// MEDIUM: Embree's binned SAH builder. HIGH (spatial splits) measured the same build time and
// no faster rays on the plane's 2.1M micro-triangles: they are small and about equal in size,
// the case splits do not help. docs/truth.md has the measurements.
constexpr RTCBuildQuality kBuildQuality = RTC_BUILD_QUALITY_MEDIUM;

// Robust: watertight triangle tests, so rays cannot slip between micro-triangles through the
// shared edges the micro-mesh makes bit-identical. Compact: leaves that index the shared vertex
// buffer instead of copying the triangles, half the resident memory (the sphere at 512: 0.54
// instead of 1.09 GB, the whole process) and a faster build, for 3-10 % slower rays.
const RTCSceneFlags kSceneFlags = RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_COMPACT;

}  // namespace

EmbreeBvh::EmbreeBvh(const MicroMesh& mesh) {
    try {
        scene_ = rtcNewScene(device_.get());
        device_.check("create a scene");
        rtcSetSceneFlags(scene_, kSceneFlags);
        rtcSetSceneBuildQuality(scene_, kBuildQuality);

        RTCGeometry geometry = rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
        device_.check("create the triangle geometry");
        rtcSetGeometryBuildQuality(geometry, kBuildQuality);
        rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                   mesh.positions.data(), 0, 3 * sizeof(float),
                                   std::size_t(mesh.vertex_count()));
        rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                   mesh.indices.data(), 0, 3 * sizeof(std::uint32_t),
                                   std::size_t(mesh.triangle_count()));
        rtcCommitGeometry(geometry);
        rtcAttachGeometry(scene_, geometry);  // geometry ID 0
        rtcReleaseGeometry(geometry);         // the scene holds it now
        device_.check("set up the micro-mesh geometry");
        rtcCommitScene(scene_);
        device_.check("build the BVH");
    } catch (...) {
        // device_ is released by its own destructor.
        if (scene_ != nullptr) {
            rtcReleaseScene(scene_);
        }
        throw;
    }
}

EmbreeBvh::~EmbreeBvh() {
    rtcReleaseScene(scene_);
}

RTCRayHit make_ray_hit(glm::vec3 origin, glm::vec3 direction, float tnear) {
    RTCRayHit ray;
    ray.ray.org_x = origin.x;
    ray.ray.org_y = origin.y;
    ray.ray.org_z = origin.z;
    ray.ray.dir_x = direction.x;
    ray.ray.dir_y = direction.y;
    ray.ray.dir_z = direction.z;
    ray.ray.tnear = tnear;
    ray.ray.tfar = std::numeric_limits<float>::infinity();
    ray.ray.time = 0.0f;
    ray.ray.mask = ~0u;
    ray.ray.id = 0;
    ray.ray.flags = 0;
    ray.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    ray.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return ray;
}

bool intersect(RTCScene scene, RTCRayHit& ray) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    rtcIntersect1(scene, &context, &ray);
    return ray.hit.geomID != RTC_INVALID_GEOMETRY_ID;
}

}  // namespace parallax
