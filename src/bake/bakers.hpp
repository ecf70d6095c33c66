// Where each kind of baked data comes from, for commands that render: one row per data kind
// (next to core/data_kinds.cpp's row), pointing at the kind's source (a table file the user
// names, else the bake cache, baking on a miss: bake_cache.hpp). A new kind adds its row here.
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <utility>

#include "bake/distance_bake.hpp"
#include "bake/horizon_map.hpp"
#include "bake/vdm_bake.hpp"
#include "bake/vdm_compress.hpp"
#include "core/scene.hpp"

namespace parallax {

// Every kind's settings.
struct BakeSettings {
    // By DataKind: the table file to read (--<kind>-table); empty: the cache.
    std::array<std::filesystem::path, kDataKindCount> table_files;
    VdmBakeOptions vdm_bake;  // its layout's depth_scale is replaced by the scene's
    VdmCompressOptions vdm_compress;
    DistanceBakeOptions distance_bake;
    HorizonBakeOptions horizon_bake;
    std::FILE* log = stderr;  // progress of a bake and cache notes; null: silent
};

struct BakerInfo {
    DataKind kind;
    // The kind's data for the scene's material and depth, from the file, the cache or a bake.
    // Throws parallax::Error naming the file and what does not match.
    std::shared_ptr<const BakedTextures> (*for_scene)(const Scene& scene,
                                                      const BakeSettings& settings);
    // What of the scene the data depends on (with the settings): equal keys, the same data.
    std::string (*scene_key)(const Scene& scene);
    // `parallax bake <kind>`: bakes the scene's table into `file` (written atomically) with a
    // progress line on settings.log; returns a one-line summary of what was baked.
    std::string (*bake_to_file)(const Scene& scene, const BakeSettings& settings,
                                const std::filesystem::path& file);
    // The cache file that for_scene reads for this scene and these settings.
    std::filesystem::path (*cache_file)(const Scene& scene, const BakeSettings& settings);
    // Bakes in about a second at the default settings, and its data stays valid (if less tight)
    // when only the depth scale changes: the viewer bakes it when it needs it and keeps it while
    // the depth slider moves. vdm's table takes tens of seconds and is exact for one depth only.
    bool interactive;
};

// Every kind of `kinds` has an interactive baker (the viewer draws it).
bool bakes_interactively(DataKinds kinds);

std::span<const BakerInfo> all_bakers();
const BakerInfo& baker_info(DataKind kind);

// Gives scenes the baked data their techniques read, keeping the last table of each kind while
// its scene key stays the same (other views, lights, sizes, techniques).
class BakedDataSource {
  public:
    explicit BakedDataSource(BakeSettings settings = {}) : settings_(std::move(settings)) {}

    // Fills every empty slot of `scene.baked` of the kinds given (default: those the scene reads,
    // scene_data_kinds).
    void attach(Scene& scene);
    void attach(Scene& scene, DataKinds kinds);

  private:
    BakeSettings settings_;
    std::array<std::pair<std::string, std::shared_ptr<const BakedTextures>>, kDataKindCount> last_;
};

}  // namespace parallax
