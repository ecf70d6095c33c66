// TruthScene's contents, for the truth renderer (and tests): the micro-mesh, its BVH and what
// they were built from.
#pragma once

#include "truth/embree_bvh.hpp"
#include "truth/micro_mesh.hpp"
#include "truth/truth_fingerprint.hpp"
#include "truth/truth_renderer.hpp"

namespace parallax {

struct TruthScene::Impl {
    TruthOptions options;
    TruthFingerprint fingerprint;
    MicroMesh mesh;  // declared before bvh: Embree reads its buffers until bvh is destroyed
    EmbreeBvh bvh;
    double build_seconds = 0.0;

    Impl(const Scene& scene, const TruthOptions& o)
        : options(o),
          fingerprint(truth_fingerprint(scene, o)),
          mesh(build_micro_mesh(scene, o)),
          bvh(mesh) {}
};

}  // namespace parallax
