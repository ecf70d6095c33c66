// The distance volume file (src/bake/distance_file.hpp): a round trip is exact, every kind of
// damage (wrong magic, other version, truncation, extra bytes, flipped bytes, other material) is
// a parallax::Error naming the file and the fault, an existing file is never overwritten unless
// asked, and the cache path changes with every input of its key.
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bake/distance_file.hpp"
#include "core/error.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"
#include "support/text_file.hpp"

namespace parallax {
namespace {

constexpr std::uint64_t kHash = 0x0123456789abcdefull;

DistanceVolume small_volume() {
    DistanceVolume v;
    v.width = 5;
    v.height = 3;
    v.slices = 4;
    v.depth_scale = 0.05f;
    v.max_distance = 0.125f;
    for (int i = 0; i < 5 * 3 * 4; ++i) {
        v.codes.push_back(std::uint8_t(i * 37 % 256));
    }
    return v;
}

void expect_read_error(const std::filesystem::path& path, const std::string& part,
                       std::optional<std::uint64_t> hash = std::nullopt) {
    testing::expect_file_error([&] { read_distance_file(path, hash); }, path, part);
}

TEST(DistanceFile, RoundTripIsExact) {
    testing::TempDir dir;
    const DistanceVolume v = small_volume();
    write_distance_file(dir / "v.pxdist", v, kHash);
    EXPECT_EQ(testing::read_text(dir / "v.pxdist").size(), 56u + v.codes.size());
    const DistanceFile read = read_distance_file(dir / "v.pxdist", kHash);
    EXPECT_EQ(read.material_hash, kHash);
    EXPECT_EQ(read.volume.width, 5);
    EXPECT_EQ(read.volume.height, 3);
    EXPECT_EQ(read.volume.slices, 4);
    EXPECT_EQ(read.volume.depth_scale, 0.05f);
    EXPECT_EQ(read.volume.max_distance, 0.125f);
    EXPECT_EQ(read.volume.codes, v.codes);
}

TEST(DistanceFile, NeverOverwritesUnlessAsked) {
    testing::TempDir dir;
    testing::write_text(dir / "v.pxdist", "keep");
    EXPECT_THROW(write_distance_file(dir / "v.pxdist", small_volume(), kHash), Error);
    EXPECT_EQ(testing::read_text(dir / "v.pxdist"), "keep");
    write_distance_file(dir / "v.pxdist", small_volume(), kHash, /*overwrite=*/true);
    EXPECT_NO_THROW(read_distance_file(dir / "v.pxdist"));
}

TEST(DistanceFile, DamageIsAnErrorNamingTheFault) {
    testing::TempDir dir;
    const std::filesystem::path good = dir / "good.pxdist";
    write_distance_file(good, small_volume(), kHash);
    const std::string bytes = testing::read_text(good);
    const auto variant = [&](const std::string& name, std::string b) {
        const std::filesystem::path p = dir / name;
        testing::write_text(p, b);
        return p;
    };
    std::string magic = bytes;
    magic[3] = 'X';
    expect_read_error(variant("magic.pxdist", magic), "is not a distance volume file");
    std::string version = bytes;
    version[8] = 9;
    expect_read_error(variant("version.pxdist", version), "format version 9");
    // Truncated anywhere: inside the magic (a prefix of it is a cut file, not another kind),
    // the header, and the payload.
    for (std::size_t size : {std::size_t(0), std::size_t(5), std::size_t(20), bytes.size() - 1}) {
        expect_read_error(variant("cut" + std::to_string(size) + ".pxdist", bytes.substr(0, size)),
                          size == 0 ? "is not a distance volume file" : "truncated");
    }
    std::string longer = bytes;
    longer.push_back('\0');
    expect_read_error(variant("long.pxdist", longer), "extra bytes");
    std::string header = bytes;
    header[13] ^= 1;  // the width
    expect_read_error(variant("header.pxdist", header), "header checksum");
    std::string payload = bytes;
    payload.back() ^= 1;
    expect_read_error(variant("payload.pxdist", payload), "payload checksum");
    expect_read_error(good, "was baked from material", kHash + 1);
    expect_read_error(dir / "missing.pxdist", "cannot read");
}

TEST(DistanceFile, CachePathFollowsXdgAndEveryKeyInput) {
    testing::TempDir dir;
    setenv("XDG_CACHE_HOME", dir.path().c_str(), 1);
    const std::filesystem::path base = distance_cache_path(kHash, 512, 512, 0.05f, 32);
    EXPECT_EQ(base.parent_path(), dir.path() / "parallax" / "distance");
    EXPECT_EQ(base.extension(), ".pxdist");
    const std::set<std::filesystem::path> paths = {
        base,
        distance_cache_path(kHash + 1, 512, 512, 0.05f, 32),
        distance_cache_path(kHash, 256, 512, 0.05f, 32),
        distance_cache_path(kHash, 512, 256, 0.05f, 32),
        distance_cache_path(kHash, 512, 512, 0.06f, 32),
        distance_cache_path(kHash, 512, 512, 0.05f, 16),
    };
    EXPECT_EQ(paths.size(), 6u);
    EXPECT_EQ(distance_cache_path(kHash, 512, 512, 0.05f, 32), base);
}

}  // namespace
}  // namespace parallax
