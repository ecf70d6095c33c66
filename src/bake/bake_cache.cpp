#include "bake/bake_cache.hpp"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <thread>

#include <fmt/format.h>

#include "bake/file_bytes.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"

namespace parallax {
namespace {

// A record bake_cost_file names; unknown when it is missing or not two numbers (a record is a
// report's number, never a reason to bake again).
BakeCost read_cost(const std::filesystem::path& record) {
    BakeCost cost;
    std::ifstream in(record);
    double seconds = -1.0;
    int threads = 0;
    if (in >> seconds >> threads && seconds >= 0.0 && threads > 0) {
        cost = {seconds, threads};
    }
    return cost;
}

}  // namespace

std::filesystem::path bake_cache_file(const DataKindInfo& kind, std::uint64_t key) {
    // The XDG base directory spec: XDG_CACHE_HOME if set to an absolute path, else ~/.cache.
    std::filesystem::path root;
    const char* xdg = std::getenv("XDG_CACHE_HOME");
    const char* home = std::getenv("HOME");
    if (xdg != nullptr && std::filesystem::path(xdg).is_absolute()) {
        root = xdg;
    } else if (home != nullptr && *home != '\0') {
        root = std::filesystem::path(home) / ".cache";
    } else {
        throw Error(
            fmt::format("cannot find a cache folder for {} tables: neither "
                        "XDG_CACHE_HOME nor HOME is set (pass a table file instead)",
                        kind.name));
    }
    return root / "parallax" / kind.name / (fmt::format("{:016x}", key) + kind.file_extension);
}

std::filesystem::path material_only_cache_file(DataKind kind, std::uint32_t format_version,
                                               std::uint64_t material_hash, int width, int height) {
    file_bytes::Writer key;
    key.u32(format_version);
    key.u64(material_hash);
    key.i32(width);
    key.i32(height);
    return bake_cache_file(data_kind_info(kind), fnv1a64(key.bytes.data(), key.bytes.size()));
}

std::filesystem::path bake_cost_file(const std::filesystem::path& cached) {
    return cached.string() + ".cost";
}

std::shared_ptr<const BakedTextures> load_or_bake(const std::filesystem::path& user_file,
                                                  const std::filesystem::path& cached,
                                                  const CachedBake& how, std::FILE* log) {
    if (!user_file.empty()) {
        return how.read(user_file);
    }
    if (std::filesystem::exists(cached)) {
        try {
            std::shared_ptr<BakedTextures> read = how.read(cached);
            read->cost = read_cost(bake_cost_file(cached));
            return read;
        } catch (const Error& e) {
            if (log != nullptr) {
                std::fprintf(log, "parallax: note: %s; baking it again\n", e.what());
            }
        }
    }
    std::filesystem::create_directories(cached.parent_path());
    const auto start = std::chrono::steady_clock::now();
    std::shared_ptr<BakedTextures> baked = how.bake(cached);
    baked->cost.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    baked->cost.threads = int(std::thread::hardware_concurrency());
    write_text_atomically(bake_cost_file(cached),
                          fmt::format("{} {}\n", baked->cost.seconds, baked->cost.threads));
    return baked;
}

}  // namespace parallax
