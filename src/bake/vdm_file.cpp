// The byte layout is documented in docs/techniques/vdm_compression.md ("File format"); the
// offsets below are that table's.
#include "bake/vdm_file.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "bake/bake_cache.hpp"
#include "bake/file_bytes.hpp"
#include "bake/vdm_bake.hpp"
#include "bake/vdm_compress_quantize.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"

namespace parallax {
namespace {

using file_bytes::Reader;
using file_bytes::Writer;

constexpr char kMagic[8] = {'P', 'L', 'X', 'V', 'D', 'M', '\0', '\n'};
// magic, version, 7 layout fields, 2 ranks, quantization, reserved, material hash, payload byte
// count, payload checksum; then the unorm8 coding tables and the header checksum.
constexpr std::size_t kFixedHeaderBytes = 80;
constexpr std::size_t kMinHeaderBytes = kFixedHeaderBytes + 8;

std::string quoted(const std::filesystem::path& path) {
    return "'" + path.string() + "'";
}

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
    throw Error("VDM table file " + quoted(path) + " " + what);
}

std::string hex(std::uint64_t value) {
    return fmt::format("{:016x}", value);
}

// What the header says, before the payload is read.
struct Header {
    VdmLayout layout;
    int rank = 0;
    int silhouette_rank = 0;
    VdmQuantization quantization = VdmQuantization::float16;
    std::uint64_t material_hash = 0;
    std::uint64_t payload_bytes = 0;
    std::uint64_t payload_checksum = 0;
    // unorm8: weights, functions, silhouette weights, silhouette functions.
    VdmFactorCoding codings[4];
    std::size_t header_bytes = 0;
};

std::uint64_t factor_values(const VdmLayout& layout, int rank, int silhouette_rank) {
    return (std::uint64_t(layout.texel_count()) + std::uint64_t(layout.column_count())) *
               std::uint64_t(rank) +
           (std::uint64_t(layout.texel_count()) + std::uint64_t(layout.silhouette_column_count())) *
               std::uint64_t(silhouette_rank);
}

std::size_t coding_floats(VdmQuantization quantization, int rank, int silhouette_rank) {
    return quantization == VdmQuantization::unorm8 ? 4 * std::size_t(rank + silhouette_rank) : 0;
}

// ---- writing ----

// The code whose decode is exactly `value`; the decode is monotone in the code, so a binary
// search finds it where rounding in encode_unorm8 lands one off.
std::uint8_t unorm8_code(float value, float scale, float offset) {
    const std::uint8_t guess = vdm_quantize::encode_unorm8(value, scale, offset);
    if (vdm_quantize::decode_unorm8(guess, scale, offset) == value) {
        return guess;
    }
    int low = 0;
    int high = 255;
    while (low < high) {
        const int middle = (low + high) / 2;
        if (vdm_quantize::decode_unorm8(std::uint8_t(middle), scale, offset) < value) {
            low = middle + 1;
        } else {
            high = middle;
        }
    }
    return std::uint8_t(low);
}

void write_factor(Writer& out, const std::vector<float>& values, int components,
                  bool component_major, VdmQuantization quantization, const VdmFactorCoding& coding,
                  const std::filesystem::path& path) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        const float value = values[i];
        float decoded = 0.0f;
        if (quantization == VdmQuantization::float16) {
            const std::uint16_t code = vdm_quantize::encode_half(value);
            decoded = vdm_quantize::decode_half(code);
            out.u16(code);
        } else {
            const auto r = std::size_t(
                vdm_quantize::component_of(i, values.size(), components, component_major));
            const std::uint8_t code = unorm8_code(value, coding.scale[r], coding.offset[r]);
            decoded = vdm_quantize::decode_unorm8(code, coding.scale[r], coding.offset[r]);
            out.u8(code);
        }
        // The file must reproduce the table bit for bit (vdm_compress.hpp: every consumer reads
        // what the file holds), so a value that is not a decoded code is refused, not rounded.
        if (std::bit_cast<std::uint32_t>(decoded) != std::bit_cast<std::uint32_t>(value)) {
            throw Error("cannot write VDM table file " + quoted(path) + ": factor value " +
                        std::to_string(value) +
                        " is not exactly representable in its quantization (tables must come "
                        "from compress_vdm or read_vdm_file)");
        }
    }
}

void check_writable(const VdmCompressed& table, const std::filesystem::path& path) {
    const VdmLayout& l = table.layout;
    const auto texels = std::size_t(l.texel_count());
    const auto r = std::size_t(std::max(table.rank, 0));
    const auto sr = std::size_t(std::max(table.silhouette_rank, 0));
    const std::size_t coding = table.quantization == VdmQuantization::unorm8 ? 1 : 0;
    const bool consistent =
        table.rank > 0 && table.silhouette_rank > 0 && table.weights.size() == texels * r &&
        table.functions.size() == r * std::size_t(l.column_count()) &&
        table.silhouette_weights.size() == texels * sr &&
        table.silhouette_functions.size() == sr * std::size_t(l.silhouette_column_count()) &&
        table.weight_coding.scale.size() == coding * r &&
        table.weight_coding.offset.size() == coding * r &&
        table.function_coding.scale.size() == coding * r &&
        table.function_coding.offset.size() == coding * r &&
        table.silhouette_weight_coding.scale.size() == coding * sr &&
        table.silhouette_weight_coding.offset.size() == coding * sr &&
        table.silhouette_function_coding.scale.size() == coding * sr &&
        table.silhouette_function_coding.offset.size() == coding * sr;
    if (!consistent) {
        throw Error("cannot write VDM table file " + quoted(path) +
                    ": the table's factor sizes do not match its layout and ranks");
    }
}

// ---- reading ----

std::vector<std::uint8_t> read_bytes(std::ifstream& in, std::size_t count) {
    std::vector<std::uint8_t> bytes(count);
    in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(count));
    bytes.resize(std::size_t(in.gcount()));
    return bytes;
}

std::ifstream open(const std::filesystem::path& path, std::uint64_t& file_bytes) {
    std::error_code error;
    file_bytes = std::filesystem::file_size(path, error);
    if (error) {
        throw Error("cannot read VDM table file " + quoted(path) + ": " + error.message());
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw Error("cannot open VDM table file " + quoted(path));
    }
    return in;
}

[[noreturn]] void truncated(const std::filesystem::path& path, std::uint64_t expected,
                            std::uint64_t found, const char* what) {
    fail(path, fmt::format("is truncated: expected {}{} bytes{}, found {}", what, expected,
                           *what ? " (the header)" : "", found));
}

void check_rank(const std::filesystem::path& path, const char* name, std::uint32_t rank, int rows,
                int cols) {
    if (rank == 0 || rank % 4 != 0 || rank > std::uint32_t(std::min(rows, cols))) {
        fail(path, fmt::format("has an invalid header: {} {} (expected a positive multiple of 4 "
                               "up to {})",
                               name, rank, std::min(rows, cols)));
    }
}

// Reads and checks everything up to the payload: magic, version, the layout against the bake's
// ranges, the ranks against the matrix, the header checksum, and the file's total size.
Header read_header(std::ifstream& in, std::uint64_t file_bytes, const std::filesystem::path& path) {
    const std::vector<std::uint8_t> fixed = read_bytes(in, kFixedHeaderBytes);
    const std::size_t magic_bytes = std::min<std::size_t>(fixed.size(), 8);
    if (magic_bytes == 0 || std::memcmp(fixed.data(), kMagic, magic_bytes) != 0) {
        fail(path, "is not a VDM table file (it does not start with the magic \"PLXVDM\\0\\n\")");
    }
    if (fixed.size() < 12) {
        truncated(path, kMinHeaderBytes, file_bytes, "at least ");
    }
    Reader reader(fixed.data() + 8, fixed.size() - 8);
    const std::uint32_t version = reader.u32();
    if (version != kVdmFormatVersion) {
        fail(path, fmt::format("has format version {}, this build reads {} (bake it again with "
                               "`parallax bake vdm`)",
                               version, kVdmFormatVersion));
    }
    if (fixed.size() < kFixedHeaderBytes) {
        truncated(path, kMinHeaderBytes, file_bytes, "at least ");
    }

    Header header;
    VdmLayout& layout = header.layout;
    layout.size = reader.i32();
    layout.polar_count = reader.i32();
    layout.azimuth_count = reader.i32();
    layout.curvature_count = reader.i32();
    layout.max_polar = reader.f32();
    layout.max_curvature = reader.f32();
    layout.depth_scale = reader.f32();
    const std::uint32_t rank = reader.u32();
    const std::uint32_t silhouette_rank = reader.u32();
    const std::uint32_t quantization = reader.u32();
    reader.u32();  // reserved
    header.material_hash = reader.u64();
    header.payload_bytes = reader.u64();
    header.payload_checksum = reader.u64();

    try {
        validate(layout);
    } catch (const Error& error) {
        // The bake's message names its flag after a "vdm bake: " prefix, which is not ours here.
        std::string what = error.what();
        const std::string prefix = "vdm bake: ";
        if (what.rfind(prefix, 0) == 0) {
            what = what.substr(prefix.size());
        }
        fail(path, "has an invalid layout in its header: " + what);
    }
    check_rank(path, "rank", rank, layout.texel_count(), layout.column_count());
    check_rank(path, "silhouette rank", silhouette_rank, layout.texel_count(),
               layout.silhouette_column_count());
    if (quantization > 1) {
        fail(path, fmt::format("has an invalid header: quantization {} (expected 0 = float16 or "
                               "1 = unorm8)",
                               quantization));
    }
    header.rank = int(rank);
    header.silhouette_rank = int(silhouette_rank);
    header.quantization = quantization == 0 ? VdmQuantization::float16 : VdmQuantization::unorm8;

    // The coding tables and the header checksum.
    const std::size_t floats =
        coding_floats(header.quantization, header.rank, header.silhouette_rank);
    header.header_bytes = kFixedHeaderBytes + 4 * floats + 8;
    const std::vector<std::uint8_t> rest = read_bytes(in, header.header_bytes - kFixedHeaderBytes);
    if (rest.size() < header.header_bytes - kFixedHeaderBytes) {
        truncated(path, header.header_bytes, file_bytes, "at least ");
    }
    std::uint64_t checksum = fnv1a64(fixed.data(), fixed.size());
    checksum = fnv1a64(rest.data(), rest.size() - 8, checksum);
    Reader tail(rest.data(), rest.size());
    if (header.quantization == VdmQuantization::unorm8) {
        const int components[4] = {header.rank, header.rank, header.silhouette_rank,
                                   header.silhouette_rank};
        for (int f = 0; f < 4; ++f) {
            for (auto* values : {&header.codings[f].scale, &header.codings[f].offset}) {
                for (int r = 0; r < components[f]; ++r) {
                    values->push_back(tail.f32());
                }
            }
        }
    }
    if (tail.u64() != checksum) {
        fail(path, "is damaged: header checksum mismatch");
    }
    const std::uint64_t expected_payload =
        factor_values(layout, header.rank, header.silhouette_rank) *
        std::uint64_t(vdm_quantize::bytes_per_value(header.quantization));
    if (header.payload_bytes != expected_payload) {
        fail(path, fmt::format("has an invalid header: payload of {} bytes, its layout and ranks "
                               "need {}",
                               header.payload_bytes, expected_payload));
    }
    const std::uint64_t expected_file = header.header_bytes + header.payload_bytes;
    if (file_bytes < expected_file) {
        truncated(path, expected_file, file_bytes, "");
    }
    if (file_bytes > expected_file) {
        fail(path, fmt::format("has {} bytes after its payload (expected {} bytes, found {})",
                               file_bytes - expected_file, expected_file, file_bytes));
    }
    return header;
}

void read_factor(Reader& in, std::vector<float>& values, std::size_t count, int components,
                 bool component_major, VdmQuantization quantization, const VdmFactorCoding& coding,
                 const std::filesystem::path& path) {
    values.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        if (quantization == VdmQuantization::float16) {
            values[i] = vdm_quantize::decode_half(in.u16());
        } else {
            const auto r =
                std::size_t(vdm_quantize::component_of(i, count, components, component_major));
            values[i] = vdm_quantize::decode_unorm8(in.u8(), coding.scale[r], coding.offset[r]);
        }
        if (!std::isfinite(values[i])) {
            fail(path, "has a non-finite factor value (the file is damaged)");
        }
    }
}

}  // namespace

void write_vdm_file(const std::filesystem::path& path, const VdmCompressed& table,
                    std::uint64_t material_hash, bool overwrite) {
    std::error_code error;
    if (!overwrite && std::filesystem::exists(path, error)) {
        throw Error("VDM table file " + quoted(path) + " already exists; not overwriting it");
    }
    check_writable(table, path);

    const VdmQuantization q = table.quantization;
    Writer payload;
    write_factor(payload, table.weights, table.rank, false, q, table.weight_coding, path);
    write_factor(payload, table.functions, table.rank, true, q, table.function_coding, path);
    write_factor(payload, table.silhouette_weights, table.silhouette_rank, false, q,
                 table.silhouette_weight_coding, path);
    write_factor(payload, table.silhouette_functions, table.silhouette_rank, true, q,
                 table.silhouette_function_coding, path);

    Writer header;
    for (char c : kMagic) {
        header.u8(std::uint8_t(c));
    }
    header.u32(kVdmFormatVersion);
    const VdmLayout& l = table.layout;
    header.i32(l.size);
    header.i32(l.polar_count);
    header.i32(l.azimuth_count);
    header.i32(l.curvature_count);
    header.f32(l.max_polar);
    header.f32(l.max_curvature);
    header.f32(l.depth_scale);
    header.u32(std::uint32_t(table.rank));
    header.u32(std::uint32_t(table.silhouette_rank));
    header.u32(q == VdmQuantization::float16 ? 0u : 1u);
    header.u32(0);  // reserved: keeps the u64 fields 8-byte aligned
    header.u64(material_hash);
    header.u64(payload.bytes.size());
    header.u64(fnv1a64(payload.bytes.data(), payload.bytes.size()));
    if (q == VdmQuantization::unorm8) {
        for (const VdmFactorCoding* coding :
             {&table.weight_coding, &table.function_coding, &table.silhouette_weight_coding,
              &table.silhouette_function_coding}) {
            for (float scale : coding->scale) {
                header.f32(scale);
            }
            for (float offset : coding->offset) {
                header.f32(offset);
            }
        }
    }
    header.u64(fnv1a64(header.bytes.data(), header.bytes.size()));

    write_file_atomically(path, [&](const std::filesystem::path& temporary) {
        std::ofstream out(temporary, std::ios::binary);
        out.write(reinterpret_cast<const char*>(header.bytes.data()),
                  std::streamsize(header.bytes.size()));
        out.write(reinterpret_cast<const char*>(payload.bytes.data()),
                  std::streamsize(payload.bytes.size()));
        out.close();
        if (!out) {
            throw Error("cannot write VDM table file " + quoted(path) + " (writing " +
                        quoted(temporary) + " failed)");
        }
    });
}

VdmCompressed read_vdm_file(const std::filesystem::path& path,
                            std::optional<std::uint64_t> expected_material_hash) {
    std::uint64_t file_bytes = 0;
    std::ifstream in = open(path, file_bytes);
    const Header header = read_header(in, file_bytes, path);
    if (expected_material_hash && *expected_material_hash != header.material_hash) {
        fail(path, "was baked from material " + hex(header.material_hash) +
                       ", the scene's material is " + hex(*expected_material_hash));
    }
    const std::vector<std::uint8_t> payload = read_bytes(in, header.payload_bytes);
    if (payload.size() != header.payload_bytes) {
        truncated(path, header.header_bytes + header.payload_bytes,
                  header.header_bytes + payload.size(), "");
    }
    if (fnv1a64(payload.data(), payload.size()) != header.payload_checksum) {
        fail(path, "is damaged: payload checksum mismatch");
    }
    for (const VdmFactorCoding& coding : header.codings) {
        for (std::size_t r = 0; r < coding.scale.size(); ++r) {
            if (!std::isfinite(coding.scale[r]) || !(coding.scale[r] >= 0.0f) ||
                !std::isfinite(coding.offset[r])) {
                fail(path, "has an invalid unorm8 scale or offset (the file is damaged)");
            }
        }
    }

    VdmCompressed table;
    table.layout = header.layout;
    table.rank = header.rank;
    table.silhouette_rank = header.silhouette_rank;
    table.quantization = header.quantization;
    table.weight_coding = header.codings[0];
    table.function_coding = header.codings[1];
    table.silhouette_weight_coding = header.codings[2];
    table.silhouette_function_coding = header.codings[3];
    const VdmLayout& l = table.layout;
    const auto texels = std::size_t(l.texel_count());
    const auto r = std::size_t(table.rank);
    const auto sr = std::size_t(table.silhouette_rank);
    const VdmQuantization q = table.quantization;
    Reader reader(payload.data(), payload.size());
    read_factor(reader, table.weights, texels * r, table.rank, false, q, table.weight_coding, path);
    read_factor(reader, table.functions, r * std::size_t(l.column_count()), table.rank, true, q,
                table.function_coding, path);
    read_factor(reader, table.silhouette_weights, texels * sr, table.silhouette_rank, false, q,
                table.silhouette_weight_coding, path);
    read_factor(reader, table.silhouette_functions, sr * std::size_t(l.silhouette_column_count()),
                table.silhouette_rank, true, q, table.silhouette_function_coding, path);
    return table;
}

std::uint64_t vdm_file_material_hash(const std::filesystem::path& path) {
    std::uint64_t file_bytes = 0;
    std::ifstream in = open(path, file_bytes);
    return read_header(in, file_bytes, path).material_hash;
}

std::filesystem::path vdm_cache_path(std::uint64_t material_hash, const VdmLayout& layout,
                                     const VdmCompressOptions& options) {
    // The key covers everything that changes the file's bytes, so a changed flag never reuses a
    // stale table; the format version is in it so an upgraded build bakes afresh.
    Writer key;
    key.u32(kVdmFormatVersion);
    key.u64(material_hash);
    key.i32(layout.size);
    key.i32(layout.polar_count);
    key.i32(layout.azimuth_count);
    key.i32(layout.curvature_count);
    key.f32(layout.max_polar);
    key.f32(layout.max_curvature);
    key.f32(layout.depth_scale);
    key.i32(options.rank);
    key.i32(options.silhouette_rank);
    key.u32(options.quantization == VdmQuantization::float16 ? 0u : 1u);
    key.u8(options.uv_weighted ? 1 : 0);
    if (options.refit_passes != 0) {  // only when set: tables cached before it existed stay valid
        key.i32(options.refit_passes);
    }
    const std::uint64_t hash = fnv1a64(key.bytes.data(), key.bytes.size());
    return bake_cache_file(data_kind_info(DataKind::vdm), hash);
}

}  // namespace parallax
