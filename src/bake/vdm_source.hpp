// Where a scene's VDM table comes from: a table file the user names, or the cache, baking on a
// miss (vdm_bake -> vdm_compress -> vdm_file). Commands that render `vdm` call this once per
// material and depth scale and put the result in Scene::vdm.
#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>

#include "bake/vdm_bake.hpp"
#include "bake/vdm_compress.hpp"
#include "bake/vdm_textures.hpp"
#include "core/scene.hpp"

namespace parallax {

struct VdmSourceOptions {
    std::filesystem::path table_file;  // empty: the cache, baking on a miss
    VdmBakeOptions bake;               // its layout's depth_scale is replaced by the scene's
    VdmCompressOptions compress;
    std::FILE* log = stderr;  // progress of a bake and cache notes; null: silent
};

// Throws parallax::Error when the file cannot be read, was baked from another material, or for
// another depth scale (naming --vdm-table and what differs). A cached file that cannot be read
// (truncated, another format version) is re-baked and replaced, with a note on `log`.
std::shared_ptr<const VdmTextures> vdm_for_scene(const Scene& scene,
                                                 const VdmSourceOptions& options);

// Bakes and compresses the table of `scene`'s material at its depth scale, with a progress
// line on `log`; `stats` receives the bake's counts when not null.
VdmCompressed bake_and_compress(const Scene& scene, const VdmSourceOptions& options,
                                VdmBakeStats* stats = nullptr);

}  // namespace parallax
