#include "cpu/coarse_surface.hpp"

#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/uv_tiling.hpp"

namespace parallax {
namespace {

// Vertex stage: object-space mesh to screen triangles.
std::vector<ScreenTriangle> transform_mesh(const Scene& scene, const glm::mat4& view_projection,
                                           int width, int height) {
    const Mesh& mesh = scene.mesh;
    const glm::mat3 linear(mesh.model);
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(linear));
    const UvTilingTerms tiling = uv_tiling_terms(scene.uv_transform);
    const float uv_factor = std::cbrt(std::fabs(glm::determinant(linear))) / tiling.mean;
    std::vector<ScreenTriangle> triangles;
    triangles.reserve(mesh.triangles.size());
    for (int i = 0; i < int(mesh.triangles.size()); ++i) {
        glm::vec4 clip[3];
        Varyings varyings[3];
        for (int k = 0; k < 3; ++k) {
            const Vertex& v = mesh.vertices[mesh.triangles[i][k]];
            const glm::vec4 world = mesh.model * glm::vec4(v.position, 1.0f);
            clip[k] = view_projection * world;
            varyings[k].world_position = glm::vec3(world);
            varyings[k].normal = normal_matrix * v.normal;
            varyings[k].tangent = linear * v.tangent;
            varyings[k].uv = glm::vec2(scene.uv_transform * glm::vec3(v.uv, 1.0f));
            varyings[k].bitangent_sign = v.bitangent_sign;
            varyings[k].uv_scale = v.uv_scale * uv_factor;
            // Curvature times length is scale-free: the model scale cancels, the tiling not.
            varyings[k].shape = tangent_shape_operator(v) * tiling.shape_scale;
        }
        setup_triangle(clip, varyings, width, height, i, triangles);
    }
    return triangles;
}

}  // namespace

glm::vec3 to_tangent_space(const SurfaceFragment& f, glm::vec3 d) {
    return glm::vec3(glm::dot(d, f.tangent), glm::dot(d, f.bitangent), glm::dot(d, f.normal));
}

CoarseSurface::CoarseSurface(const Scene& scene) : scene_(&scene) {
    const SceneDescription& d = scene.description;
    eye_ = d.camera.eye();
    texture_size_ = glm::vec2(scene.texture.levels[0].width, scene.texture.levels[0].height);
    const glm::mat4 view_projection =
        d.camera.projection(float(d.width) / float(d.height)) * d.camera.view();
    triangles_ = transform_mesh(scene, view_projection, d.width, d.height);
    bins_ = bin_triangles(triangles_, d.width, d.height);
}

void CoarseSurface::for_each_tile(const std::function<void(const Tile&)>& shade) const {
    const int width = scene_->description.width;
    const int height = scene_->description.height;
    const int tile_count = bins_.tiles_x * bins_.tiles_y;
    tbb::parallel_for(tbb::blocked_range<int>(0, tile_count),
                      [&](const tbb::blocked_range<int>& r) {
                          Tile tile;
                          tile.surface_ = this;
                          for (int index = r.begin(); index != r.end(); ++index) {
                              tile.rect = bins_.rect(index, width, height);
                              tile.bin_ = &bins_.triangles[index];
                              rasterize_tile(triangles_, *tile.bin_, tile.rect, tile.visible_);
                              shade(tile);
                          }
                      });
}

bool CoarseSurface::Tile::fragment(int x, int y, SurfaceFragment& out) const {
    const int index = visible_[(y - rect.y0) * (rect.x1 - rect.x0) + (x - rect.x0)];
    if (index < 0) {
        return false;
    }
    surface_->fragment_on(index, x, y, out);
    return true;
}

bool CoarseSurface::Tile::fragment_behind(int x, int y, const SurfaceFragment& front,
                                          SurfaceFragment& out) const {
    const int index = covering_triangle_behind(surface_->triangles_, *bin_, x, y, front.ndc_depth,
                                               front.triangle);
    if (index < 0) {
        return false;
    }
    surface_->fragment_on(index, x, y, out);
    return true;
}

// Fragment setup at the pixel centre: perspective-correct varyings, the re-orthonormalised
// tangent frame, the view vector, and the footprint: the uv at the neighbouring pixel centre of
// the pixel's 2x2 quad, on the same triangle's plane (what a GPU quad's fine
// derivatives see; rows count from the top here and from the bottom in GL, and an even image
// height keeps the quads aligned).
void CoarseSurface::fragment_on(int index, int x, int y, SurfaceFragment& out) const {
    const ScreenTriangle& t = triangles_[index];
    const glm::vec2 centre(float(x) + 0.5f, float(y) + 0.5f);
    const glm::vec3 b = screen_weights(t, centre);
    const Varyings f =
        blend(t.varyings[0], t.varyings[1], t.varyings[2], perspective_weights(t, b));
    const auto uv_at = [&](glm::vec2 p) {
        const glm::vec3 w = perspective_weights(t, screen_weights(t, p));
        return t.varyings[0].uv * w.x + t.varyings[1].uv * w.y + t.varyings[2].uv * w.z;
    };
    // GL's fine derivatives (dFdxFine, dFdyFine) difference the two pixels of the pixel's 2x2
    // quad: forward from an even column or row, backward from an odd one. The same here.
    out.duv_dx = x % 2 == 0 ? uv_at(centre + glm::vec2(1.0f, 0.0f)) - f.uv
                            : f.uv - uv_at(centre - glm::vec2(1.0f, 0.0f));
    out.duv_dy = y % 2 == 0 ? uv_at(centre + glm::vec2(0.0f, 1.0f)) - f.uv
                            : f.uv - uv_at(centre - glm::vec2(0.0f, 1.0f));

    out.world_position = f.world_position;
    out.normal = glm::normalize(f.normal);
    out.tangent = glm::normalize(f.tangent - out.normal * glm::dot(out.normal, f.tangent));
    out.bitangent = (f.bitangent_sign < 0.0f ? -1.0f : 1.0f) * glm::cross(out.normal, out.tangent);
    out.uv = f.uv;
    out.uv_scale = f.uv_scale;
    out.shape_ts = f.shape;
    const Mesh& mesh = scene_->mesh;
    out.part = mesh.vertices[mesh.triangles[std::size_t(t.source_triangle)][0]].part;
    out.triangle = index;
    out.ndc_depth = t.ndc_depth[0] * b.x + t.ndc_depth[1] * b.y + t.ndc_depth[2] * b.z;
    const glm::vec3 to_eye = eye_ - f.world_position;
    out.eye_distance = glm::length(to_eye);
    out.to_eye = to_eye / out.eye_distance;
    out.view_ts = to_tangent_space(out, out.to_eye);
    out.lod = shader::footprint_lod(texture_size_, out.duv_dx, out.duv_dy);
}

}  // namespace parallax
