// What baked data costs, for the report's memory and precompute columns (issue 14, item 4): the
// bytes its textures take on the GPU as uploaded, and the bake's wall time, which the cache keeps
// beside its file so that a table baked once still reports what it took.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "bake/bake_cache.hpp"
#include "support/temp_dir.hpp"

namespace parallax {
namespace {

// Baked data with three textures of known sizes; attach and describe are never called here.
class SizedTextures : public BakedTextures {
  public:
    SizedTextures() {
        for (const int side : {4, 2, 1}) {
            mips.levels.push_back({side, side, std::vector<glm::vec4>(std::size_t(side * side))});
        }
        mips.storage = TexelStorage::rgba16f;
        array.width = 2;
        array.height = 2;
        array.layers = 3;
        volume.width = volume.height = volume.depth = 2;
        volume.storage = TexelStorage::r8_unorm;
    }
    DataKind kind() const override { return DataKind::maxmip; }
    std::vector<BakedSlot> slots() const override {
        return {{"mips", &mips}, {"array", &array}, {"volume", &volume}};
    }
    std::vector<BakedUniform> uniforms() const override { return {}; }
    void attach(shader::BakedData&) const override {}
    nlohmann::json describe() const override { return {}; }

    Texture2D mips;
    Texture2DArray array;
    Texture3D volume;
};

TEST(BakeCost, GpuBytesAsUploaded) {
    // (16 + 4 + 1) texels of 8 bytes, 2 x 2 x 3 of 16, 2 x 2 x 2 of 1.
    EXPECT_EQ(gpu_bytes(SizedTextures()), 21u * 8u + 12u * 16u + 8u);
}

TEST(BakeCost, TheCacheKeepsTheBakesTime) {
    testing::TempDir dir;
    const std::filesystem::path cached = dir / "kind" / "table.bin";
    int bakes = 0, reads = 0;
    CachedBake how;
    how.bake = [&](const std::filesystem::path& file) -> std::shared_ptr<BakedTextures> {
        ++bakes;
        std::this_thread::sleep_for(std::chrono::milliseconds(30));
        std::ofstream(file) << "table";
        return std::make_shared<SizedTextures>();
    };
    how.read = [&](const std::filesystem::path&) -> std::shared_ptr<BakedTextures> {
        ++reads;
        return std::make_shared<SizedTextures>();
    };
    const auto baked = load_or_bake({}, cached, how, nullptr);
    EXPECT_EQ(bakes, 1);
    // At least the 30 ms the bake slept; threads: this machine's.
    EXPECT_GE(baked->cost.seconds, 0.03);
    EXPECT_EQ(baked->cost.threads, int(std::thread::hardware_concurrency()));
    EXPECT_TRUE(std::filesystem::exists(bake_cost_file(cached)));

    // From the cache: read, not baked, with the bake's own time (printed shortest, read back
    // exactly).
    const auto again = load_or_bake({}, cached, how, nullptr);
    EXPECT_EQ(bakes, 1);
    EXPECT_EQ(reads, 1);
    EXPECT_EQ(again->cost.seconds, baked->cost.seconds);
    EXPECT_EQ(again->cost.threads, baked->cost.threads);

    // A user's table file has no record; a damaged record is unknown, never a reason to bake.
    EXPECT_LT(load_or_bake(dir / "mine.bin", cached, how, nullptr)->cost.seconds, 0.0);
    std::ofstream(bake_cost_file(cached)) << "fast";
    EXPECT_LT(load_or_bake({}, cached, how, nullptr)->cost.seconds, 0.0);
    EXPECT_EQ(bakes, 1);
}

}  // namespace
}  // namespace parallax
