// A scene: what to render (material, mesh, camera, light, technique and its parameters, image
// size), first as a plain description that the CLI flags and the scene JSON file fill in and the
// frame's sidecar records, then built into the data the renderers read.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "core/baked_textures.hpp"
#include "core/camera.hpp"
#include "core/height_lod.hpp"
#include "core/light.hpp"
#include "core/material.hpp"
#include "core/mesh.hpp"
#include "core/normal_map.hpp"
#include "core/procedural_materials.hpp"
#include "core/scene_validation.hpp"
#include "core/shared_code.hpp"
#include "core/techniques.hpp"
#include "core/texture.hpp"

namespace parallax {

// Where the material comes from: a built-in procedural material, or files.
struct MaterialSource {
    std::string builtin = "bricks";  // used when `albedo` is empty
    int builtin_size = 512;          // texels per side of a built-in material
    std::string albedo;              // RGBA file (height in A), or albedo with `height`
    std::string height;              // optional separate height file
    HeightReading reading;           // how the files' height data becomes D (channel, remap)
    std::string normal_map;          // optional tangent-space normal map (core/normal_map.hpp)
    bool normal_map_y_down = false;  // its green channel points along -v (DirectX's convention)
};

// A material file's keys of the scene JSON ("albedo", "height", "height_is_depth",
// "height_channel", "height_midlevel", "height_scale", "normal_map", "normal_map_y": "up" or
// "down"): scene_to_json's material and compare's material_files write the same.
nlohmann::json material_file_json(const MaterialSource& m);
// "up" or "down" (--normal-map-y, the key normal_map_y): true for down; Error naming `where`
// otherwise.
bool normal_map_y_from_name(const std::string& name, const std::string& where);
// The material's name as Material::name will be: the built-in's, or the albedo file's stem.
std::string material_source_name(const MaterialSource& m);

// Blinn-Phong constants (shaders/common/shading.glsl), linear RGB.
struct ShadingSettings {
    float ambient = 0.12f;
    float specular = 0.25f;
    float shininess = 48.0f;
};

// Where the colour's self-shadowing comes from (--shadows METHOD): the technique's own method
// (its registry row's shadow_method), or the horizon map's (common/horizon_shadow.glsl), which
// every technique in shared code takes.
enum class ShadowMethod { own, horizon };
// "own", "horizon": the scene key's and --shadows' names.
const char* shadow_method_name(ShadowMethod m);
// The method of that name; throws parallax::Error "<where>: expected own or horizon, got ..."
// for any other.
ShadowMethod shadow_method_from_name(const std::string& name, const std::string& where);

struct SceneDescription {
    MaterialSource material;
    std::string mesh = "plane";  // a shape, or several placed ones (core/mesh_parts.hpp)
    int mesh_segments = 64;
    // uv repeats along u and along v on top of the mesh's own tiling (core/uv_tiling.hpp: a
    // tiling that differs per axis stretches the texels, e.g. 1,2 makes a 512x256 texture's
    // texels square on the plane).
    glm::vec2 uv_tiling{1.0f};
    OrbitCamera camera;
    Light light;
    Technique technique = Technique::pom;
    float depth_scale = 0.05f;  // shell depth in uv units
    int min_layers = 8;
    int max_layers = 32;
    int iterations = 4;
    int refinement_steps = 5;  // relief and secant (Bevy's relief default)
    int silhouettes = 0;       // layered searches: 1 marches in a shell curved with the mesh
    HeightLod height_lod = kDefaultHeightLod;  // level of the techniques' height fetches
    bool shadows = false;  // darken self-shadowed points in the colour (truth: shadow rays)
    ShadowMethod shadow_method = ShadowMethod::own;  // how, for a technique in shared code
    // Visibility by the seen point's depth, not the coarse surface's (gl_FragDepth on the GPU):
    // displaced surfaces then meet other surfaces where they really do. Off keeps the GPU's
    // early depth test (docs/renderer.md, "Pixel depth offset").
    bool pixel_depth_offset = true;
    int width = 1280;
    int height = 720;
    ShadingSettings shading;
};

nlohmann::json scene_to_json(const SceneDescription& scene);
// Reads the keys of scene_to_json (any subset; missing keys keep the values in `base`).
// `source` names the file in error messages; `origin`, when given, records the keys read, for
// validate() (core/scene_validation.hpp) to name them. Checks types only: ranges are validate's.
SceneDescription scene_from_json(const nlohmann::json& json, const SceneDescription& base,
                                 const std::string& source, SceneOrigin* origin = nullptr);
SceneDescription load_scene_file(const std::filesystem::path& path, const SceneDescription& base,
                                 SceneOrigin* origin = nullptr);

// The scene shades the horizon map's shadows: shadows on with the method `horizon`, and a
// technique in shared code (truth keeps its shadow rays).
bool horizon_shadows(const SceneDescription& scene);
// The baked data kinds the scene reads: its technique's, and the horizon map for
// horizon_shadows.
DataKinds scene_data_kinds(const SceneDescription& scene);

// `scene` as rendered with `technique` by a command that renders several (gallery, bench):
// shadows stay on only for a technique that shadows itself, or with the horizon map's method.
SceneDescription with_technique(SceneDescription scene, Technique technique);

// The built scene: the renderers read only this.
struct Scene {
    SceneDescription description;
    Material material;
    Texture2D texture;     // the material as a mip-mapped, repeat-wrapped, trilinear texture
    NormalMap normal_map;  // MaterialSource::normal_map's, or flat_normal_map() without one
    Mesh mesh;
    glm::mat3 uv_transform{1.0f};  // applied to mesh uv: uv' = (uv_transform * (uv, 1)).xy
    // The baked data of the kinds the technique reads (src/bake/bakers.hpp loads or bakes it);
    // build_scene leaves it empty, and renderers refuse a technique without its data.
    BakedDataSet baked;
};

Scene build_scene(const SceneDescription& description);

// The first kind of baked data the scene reads (scene_data_kinds) and has not got; null when it
// has them all.
const DataKindInfo* missing_baked_data(const Scene& scene);
// Throws parallax::Error naming the technique, the data kind and how to make it when
// missing_baked_data finds one.
void require_baked_data(const Scene& scene);

// The shared-code parameter struct for this scene (lod and height_lod are set per pixel by
// the renderer; height_lod_policy is the scene's).
shader::TechniqueParams technique_params(const SceneDescription& scene);

}  // namespace parallax
