// The VDM table file (src/bake/vdm_file.hpp): a round trip is bit-exact, every kind of damage
// (truncation anywhere, wrong magic, other version, flipped bytes, other material) is a
// parallax::Error naming the file and the fault, an existing file is never overwritten unless
// asked, and the cache path follows XDG and changes with every input of the key.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bake/vdm_compress.hpp"
#include "bake/vdm_file.hpp"
#include "core/error.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace parallax {
namespace {

constexpr std::uint64_t kHash = 0x0123456789abcdefull;

// A small table with a silhouette, compressed: 16² texels, 8 x 8 x 4 directions.
VdmCompressed small_table(VdmQuantization quantization) {
    VdmRawTable raw;
    raw.layout.size = 16;
    raw.layout.polar_count = 8;
    raw.layout.azimuth_count = 8;
    raw.layout.curvature_count = 4;
    const VdmLayout& l = raw.layout;
    raw.depth_fraction.resize(std::size_t(l.texel_count()) * l.column_count());
    raw.max_polar.resize(std::size_t(l.texel_count()) * l.silhouette_column_count());
    for (std::size_t i = 0; i < raw.depth_fraction.size(); ++i) {
        raw.depth_fraction[i] = 0.5f + 0.3f * std::sin(0.37f * float(i));
    }
    for (std::size_t i = 0; i < raw.max_polar.size(); ++i) {
        raw.max_polar[i] = 1.2f + 0.3f * std::cos(0.11f * float(i));
    }
    return compress_vdm(raw, {8, 4, quantization});
}

std::vector<char> bytes_of(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::filesystem::path& path, const std::vector<char>& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
}

void expect_read_error(const std::filesystem::path& path, const std::string& part,
                       std::optional<std::uint64_t> hash = std::nullopt) {
    testing::expect_file_error([&] { read_vdm_file(path, hash); }, path, part);
}

void expect_same(const VdmCompressed& a, const VdmCompressed& b) {
    EXPECT_EQ(a.layout.size, b.layout.size);
    EXPECT_EQ(a.layout.polar_count, b.layout.polar_count);
    EXPECT_EQ(a.layout.azimuth_count, b.layout.azimuth_count);
    EXPECT_EQ(a.layout.curvature_count, b.layout.curvature_count);
    EXPECT_EQ(a.layout.max_polar, b.layout.max_polar);
    EXPECT_EQ(a.layout.max_curvature, b.layout.max_curvature);
    EXPECT_EQ(a.layout.depth_scale, b.layout.depth_scale);
    EXPECT_EQ(a.rank, b.rank);
    EXPECT_EQ(a.silhouette_rank, b.silhouette_rank);
    EXPECT_EQ(a.quantization, b.quantization);
    // operator== on the vectors compares every float exactly.
    EXPECT_EQ(a.weights, b.weights);
    EXPECT_EQ(a.functions, b.functions);
    EXPECT_EQ(a.silhouette_weights, b.silhouette_weights);
    EXPECT_EQ(a.silhouette_functions, b.silhouette_functions);
    for (auto [x, y] : {std::pair{&a.weight_coding, &b.weight_coding},
                        {&a.function_coding, &b.function_coding},
                        {&a.silhouette_weight_coding, &b.silhouette_weight_coding},
                        {&a.silhouette_function_coding, &b.silhouette_function_coding}}) {
        EXPECT_EQ(x->scale, y->scale);
        EXPECT_EQ(x->offset, y->offset);
    }
}

class VdmFile : public ::testing::TestWithParam<VdmQuantization> {
  protected:
    testing::TempDir dir;
};

TEST_P(VdmFile, RoundTripIsBitExact) {
    const VdmCompressed table = small_table(GetParam());
    const auto path = dir / "table.vdm";
    write_vdm_file(path, table, kHash);
    // The header (80 fixed bytes, unorm8's 4 (8 + 4) scales and offsets, 8 of checksum) and the
    // payload (stored_bytes).
    const std::size_t header = 88 + (GetParam() == VdmQuantization::unorm8 ? 4 * 4 * 12 : 0);
    EXPECT_EQ(std::filesystem::file_size(path), header + std::size_t(table.stored_bytes()));
    expect_same(read_vdm_file(path), table);
    expect_same(read_vdm_file(path, kHash), table);
    EXPECT_EQ(vdm_file_material_hash(path), kHash);
    // Writing what was read gives the same bytes: the decode is the inverse of the encode.
    const auto again = dir / "again.vdm";
    write_vdm_file(again, read_vdm_file(path), kHash);
    EXPECT_EQ(bytes_of(again), bytes_of(path));
}

TEST_P(VdmFile, EveryTruncationIsAnError) {
    const auto path = dir / "table.vdm";
    write_vdm_file(path, small_table(GetParam()), kHash);
    const std::vector<char> bytes = bytes_of(path);
    const std::size_t header = 88 + (GetParam() == VdmQuantization::unorm8 ? 4 * 4 * 12 : 0);
    // Inside the magic, the version, the fixed fields, (unorm8) the scales, the header checksum,
    // the payload's start, middle and last byte.
    std::set<std::size_t> lengths = {3,
                                     8,
                                     10,
                                     12,
                                     40,
                                     79,
                                     80,
                                     header - 8,
                                     header - 1,
                                     header,
                                     header + 1,
                                     (header + bytes.size()) / 2,
                                     bytes.size() - 1};
    if (GetParam() == VdmQuantization::unorm8) {
        lengths.insert({81, 120, 160});
    }
    for (std::size_t length : lengths) {
        SCOPED_TRACE("length " + std::to_string(length));
        const auto cut = dir / ("cut" + std::to_string(length) + ".vdm");
        write_bytes(cut, std::vector<char>(bytes.begin(), bytes.begin() + long(length)));
        expect_read_error(cut, length < header
                                   ? "is truncated: expected at least "
                                   : "is truncated: expected " + std::to_string(bytes.size()) +
                                         " bytes, found " + std::to_string(length));
    }
    const auto empty = dir / "empty.vdm";
    write_bytes(empty, {});
    expect_read_error(empty, "is not a VDM table file");
}

INSTANTIATE_TEST_SUITE_P(Quantizations, VdmFile,
                         ::testing::Values(VdmQuantization::float16, VdmQuantization::unorm8));

class VdmFileDamage : public ::testing::Test {
  protected:
    void SetUp() override {
        write_vdm_file(path, small_table(VdmQuantization::float16), kHash);
        bytes = bytes_of(path);
    }
    // A copy with one change, written next to the original.
    std::filesystem::path damaged(const std::string& name, std::size_t offset, char value) {
        std::vector<char> copy = bytes;
        copy[offset] = value;
        const auto out = dir / name;
        write_bytes(out, copy);
        return out;
    }
    testing::TempDir dir;
    std::filesystem::path path = dir / "table.vdm";
    std::vector<char> bytes;
};

TEST_F(VdmFileDamage, WrongMagic) {
    expect_read_error(damaged("magic.vdm", 0, 'Q'), "is not a VDM table file");
    const auto png = dir / "image.png";
    write_bytes(png, {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n', 0, 0, 0, 0});
    expect_read_error(png, "is not a VDM table file");
}

TEST_F(VdmFileDamage, OtherVersion) {
    expect_read_error(damaged("v2.vdm", 8, 2), "has format version 2, this build reads 1");
    // The version is checked before anything after it, so a future layout is not misread.
    std::vector<char> v7(bytes.begin(), bytes.begin() + 12);
    v7[8] = 7;
    const auto short_v7 = dir / "v7.vdm";
    write_bytes(short_v7, v7);
    expect_read_error(short_v7, "has format version 7, this build reads 1");
}

TEST_F(VdmFileDamage, FlippedPayloadByteFailsTheChecksum) {
    for (std::size_t offset : {std::size_t(88), bytes.size() / 2, bytes.size() - 1}) {
        expect_read_error(
            damaged("flip" + std::to_string(offset) + ".vdm", offset, char(bytes[offset] ^ 0x10)),
            "is damaged: payload checksum mismatch");
    }
}

TEST_F(VdmFileDamage, FlippedHeaderByteIsCaught) {
    // depth_scale's low mantissa byte: still in range, so only the header checksum sees it.
    expect_read_error(damaged("depth.vdm", 36, char(bytes[36] ^ 0x01)),
                      "is damaged: header checksum mismatch");
    // The material hash: without a header checksum this would pass as another material's table.
    expect_read_error(damaged("hash.vdm", 60, char(bytes[60] ^ 0x01)),
                      "is damaged: header checksum mismatch");
}

TEST_F(VdmFileDamage, HeaderValuesOutOfRange) {
    // Checked against the bake's ranges and the matrix before anything is allocated.
    expect_read_error(damaged("size.vdm", 12, 0),
                      "has an invalid layout in its header: --table-size must be in");
    expect_read_error(damaged("rank.vdm", 40, 6), "has an invalid header: rank 6");
    expect_read_error(damaged("rank2.vdm", 43, 1), "has an invalid header: rank 16777224");
    expect_read_error(damaged("silrank.vdm", 44, 64), "has an invalid header: silhouette rank 64");
    expect_read_error(damaged("quant.vdm", 48, 5), "has an invalid header: quantization 5");
}

TEST_F(VdmFileDamage, TrailingBytes) {
    std::vector<char> longer = bytes;
    longer.push_back(0);
    const auto out = dir / "long.vdm";
    write_bytes(out, longer);
    expect_read_error(out, "has 1 bytes after its payload");
}

TEST_F(VdmFileDamage, OtherMaterial) {
    expect_read_error(path,
                      "was baked from material 0123456789abcdef, the scene's material is "
                      "00000000000000ff",
                      0xffu);
}

TEST_F(VdmFileDamage, MissingFile) {
    expect_read_error(dir / "missing.vdm", "cannot read VDM table file");
}

TEST(VdmFileWrite, NeverOverwritesUnlessAsked) {
    testing::TempDir dir;
    const auto path = dir / "table.vdm";
    const VdmCompressed a = small_table(VdmQuantization::float16);
    const VdmCompressed b = small_table(VdmQuantization::unorm8);
    write_vdm_file(path, a, kHash);
    const std::vector<char> before = bytes_of(path);
    try {
        write_vdm_file(path, b, kHash);
        ADD_FAILURE() << "overwrote " << path;
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("'" + path.string() + "' already exists"),
                  std::string::npos)
            << error.what();
    }
    EXPECT_EQ(bytes_of(path), before);
    write_vdm_file(path, b, kHash, true);
    expect_same(read_vdm_file(path), b);
    // Nothing but the table in the folder: the atomic write leaves no temporary behind.
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
}

TEST(VdmFileWrite, RefusesValuesTheQuantizationCannotHold) {
    testing::TempDir dir;
    VdmCompressed table = small_table(VdmQuantization::float16);
    table.weights[5] = 0.1f;  // 0.1 is not a float16: the file could not give it back
    try {
        write_vdm_file(dir / "t.vdm", table, kHash);
        ADD_FAILURE() << "wrote an unrepresentable value";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("not exactly representable"), std::string::npos)
            << error.what();
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "t.vdm"));
    table = small_table(VdmQuantization::float16);
    table.functions.pop_back();
    EXPECT_THROW(write_vdm_file(dir / "t.vdm", table, kHash), Error);
    EXPECT_FALSE(std::filesystem::exists(dir / "t.vdm"));
}

// Sets an environment variable for the scope, restoring its old value after.
class ScopedEnv {
  public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) {
            old_ = old;
        }
        value ? setenv(name, value, 1) : unsetenv(name);
    }
    ~ScopedEnv() { old_ ? setenv(name_, old_->c_str(), 1) : unsetenv(name_); }

  private:
    const char* name_;
    std::optional<std::string> old_;
};

TEST(VdmCachePath, FollowsXdgAndKeysEveryInput) {
    const VdmLayout layout;
    const VdmCompressOptions options;
    {
        ScopedEnv xdg("XDG_CACHE_HOME", "/cache/root");
        const auto path = vdm_cache_path(kHash, layout, options);
        EXPECT_EQ(path.parent_path(), std::filesystem::path("/cache/root/parallax/vdm"));
        EXPECT_EQ(path.extension(), ".vdm");
        EXPECT_EQ(path.stem().string().size(), 16u);
        EXPECT_EQ(path.stem().string().find_first_not_of("0123456789abcdef"), std::string::npos);
        EXPECT_EQ(vdm_cache_path(kHash, layout, options), path);  // deterministic
    }
    ScopedEnv home("HOME", "/home/someone");
    for (const char* xdg_value : {static_cast<const char*>(nullptr), "relative/cache"}) {
        // Unset, or relative (which the XDG spec says to ignore): ~/.cache.
        ScopedEnv xdg("XDG_CACHE_HOME", xdg_value);
        EXPECT_EQ(vdm_cache_path(kHash, layout, options).parent_path(),
                  std::filesystem::path("/home/someone/.cache/parallax/vdm"));
    }
    ScopedEnv xdg("XDG_CACHE_HOME", nullptr);
    std::set<std::string> names = {vdm_cache_path(kHash, layout, options).filename()};
    const auto add = [&](std::uint64_t hash, VdmLayout l, VdmCompressOptions o) {
        EXPECT_TRUE(names.insert(vdm_cache_path(hash, l, o).filename()).second)
            << "a changed input kept the key";
    };
    add(kHash + 1, layout, options);
    VdmLayout l = layout;
    l.size = 64;
    add(kHash, l, options);
    l = layout;
    l.polar_count = 9;
    add(kHash, l, options);
    l = layout;
    l.azimuth_count = 16;
    add(kHash, l, options);
    l = layout;
    l.curvature_count = 8;
    add(kHash, l, options);
    l = layout;
    l.max_polar = 1.0f;
    add(kHash, l, options);
    l = layout;
    l.max_curvature = 2.0f;
    add(kHash, l, options);
    l = layout;
    l.depth_scale = 0.1f;
    add(kHash, l, options);
    VdmCompressOptions o = options;
    o.rank = 16;
    add(kHash, layout, o);
    o = options;
    o.silhouette_rank = 4;
    add(kHash, layout, o);
    o = options;
    o.quantization = options.quantization == VdmQuantization::unorm8 ? VdmQuantization::float16
                                                                     : VdmQuantization::unorm8;
    add(kHash, layout, o);
    o = options;
    o.uv_weighted = !options.uv_weighted;
    add(kHash, layout, o);
    o = options;
    o.refit_passes = 8;
    add(kHash, layout, o);
}

}  // namespace
}  // namespace parallax
