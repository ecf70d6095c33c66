#include <chrono>

#include "truth/truth_scene_impl.hpp"

namespace parallax {

TruthScene::TruthScene(const Scene& scene, const TruthOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    impl_ = std::make_unique<Impl>(scene, options);
    impl_->build_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TruthScene::~TruthScene() = default;

std::int64_t TruthScene::triangle_count() const {
    return impl_->mesh.triangle_count();
}

double TruthScene::build_seconds() const {
    return impl_->build_seconds;
}

std::int64_t TruthScene::memory_bytes() const {
    return impl_->mesh.memory_bytes() + impl_->bvh.memory_bytes();
}

}  // namespace parallax
