// The coarse mesh as the renderers see it per pixel: vertex stage, tile binning and visibility
// (rasterizer.hpp), then, for each covered pixel, the fragment a technique starts from: the
// interpolated tangent frame, the view vector in tangent space and the pixel's footprint. Both
// the technique renderer and the ground truth use it, so they agree on every input but the hit.
#pragma once

#include <functional>
#include <vector>

#include "core/scene.hpp"
#include "cpu/rasterizer.hpp"

namespace parallax {

// The coarse surface at one pixel centre.
struct SurfaceFragment {
    glm::vec3 world_position;  // on the coarse surface
    glm::vec3 normal;  // unit; tangent and bitangent complete the frame (docs/conventions.md)
    glm::vec3 tangent;
    glm::vec3 bitangent;
    glm::vec2 uv;        // after the uv transform, unwrapped
    float uv_scale;      // world length of one uv unit here
    glm::vec3 to_eye;    // unit, world space
    glm::vec3 view_ts;   // to_eye in the tangent frame
    float eye_distance;  // eye to world_position
    glm::vec2 duv_dx;    // uv difference to the neighbouring pixel of the 2x2 quad, along x
    glm::vec2 duv_dy;    // and y (GL's fine derivatives): the footprint
    float lod;           // shading's level: footprint_lod (shaders/common/footprint.glsl)
    glm::vec3 shape_ts;  // shape operator in the tangent frame, 1/uv units (mesh.hpp)
    int part;            // the shape of the mesh it lies on (Vertex::part)
    int triangle;        // the screen triangle it lies on, and its depth there: where to look
    float ndc_depth;     // for the fragment behind it when a technique discards this one
};

// Expresses a world-space direction in a fragment's tangent frame.
glm::vec3 to_tangent_space(const SurfaceFragment& f, glm::vec3 world_direction);

class CoarseSurface {
  public:
    // One tile of the frame, rasterized: which pixels the mesh covers, and their fragments.
    class Tile {
      public:
        TileRect rect;
        // The fragment at pixel (x, y) of this tile; false where the mesh does not cover it.
        bool fragment(int x, int y, SurfaceFragment& out) const;
        // The next fragment behind `front` at pixel (x, y) (what a GPU's depth test keeps when
        // the front one is discarded); false where nothing else covers the pixel.
        bool fragment_behind(int x, int y, const SurfaceFragment& front,
                             SurfaceFragment& out) const;

      private:
        friend class CoarseSurface;
        const CoarseSurface* surface_ = nullptr;
        const std::vector<int>* bin_ = nullptr;
        std::vector<int> visible_;
    };

    // Transforms and bins the scene's mesh for a width x height frame of its camera.
    explicit CoarseSurface(const Scene& scene);

    // Rasterizes every tile, in parallel (oneTBB), and calls `shade` once per tile.
    void for_each_tile(const std::function<void(const Tile&)>& shade) const;

  private:
    // Fragment setup of pixel (x, y) on screen triangle `index`.
    void fragment_on(int index, int x, int y, SurfaceFragment& out) const;

    const Scene* scene_;
    glm::vec3 eye_;
    glm::vec2 texture_size_;
    std::vector<ScreenTriangle> triangles_;
    TileBins bins_;
};

}  // namespace parallax
