// Shared pieces of the truth tests: in-memory scenes whose height field is a closed-form
// function, the pixel rays computed independently of the renderers, and wrap-aware texel
// distances.
#pragma once

#include <cmath>
#include <functional>

#include "core/scene.hpp"

namespace parallax::testing {

// A size x size material with albedo 0.5 and height D = height(uv) sampled at the texel
// centres (texel (i, j), j counted from the bottom as in GL, is centred at ((i + .5) / size,
// (j + .5) / size)), on `description`'s mesh, as a texture with the given wrap mode.
inline Scene height_field_scene(const SceneDescription& description, int size,
                                const std::function<float(glm::vec2)>& height,
                                Wrap wrap = Wrap::repeat) {
    Scene scene;
    scene.description = description;
    scene.material.name = "test-height-field";
    scene.material.rgba = ImageF(size, size, 4, 0.5f);
    for (int row = 0; row < size; ++row) {
        // Image row 0 is the top of the picture: v near 1 (docs/conventions.md).
        const float v = (float(size - 1 - row) + 0.5f) / float(size);
        for (int i = 0; i < size; ++i) {
            const float u = (float(i) + 0.5f) / float(size);
            scene.material.rgba.samples[(std::size_t(row) * size + i) * 4 + 3] = height({u, v});
        }
    }
    scene.material.hash = material_hash(scene.material.rgba);
    scene.texture = make_texture(scene.material.rgba, wrap);
    MeshOptions options;
    options.segments = description.mesh_segments;
    scene.mesh = make_mesh(description.mesh, options);
    return scene;
}

inline Scene constant_height_scene(const SceneDescription& description, float height) {
    return height_field_scene(description, 64, [height](glm::vec2) { return height; });
}

// The plane is 2 x 2 at y = 0 with u = x + 1 and v = 1 - z, uv_scale 1 (docs/meshes.md).
inline glm::dvec2 plane_uv(glm::dvec3 p) {
    return {p.x + 1.0, 1.0 - p.z};
}

struct Ray {
    glm::dvec3 origin;
    glm::dvec3 direction;  // unit
};

// The ray from the eye through the centre of pixel (x, y), row 0 at the top, from the camera's
// frame and field of view (not from the inverse of its matrices, as the renderer does).
inline Ray pixel_ray(const SceneDescription& d, int x, int y) {
    const glm::dmat4 view(d.camera.view());
    // The rows of the view's rotation are the camera's right, up and backward axes.
    const glm::dvec3 right(view[0][0], view[1][0], view[2][0]);
    const glm::dvec3 up(view[0][1], view[1][1], view[2][1]);
    const glm::dvec3 back(view[0][2], view[1][2], view[2][2]);
    const double tan_half = std::tan(glm::radians(double(d.camera.fov_y_deg)) / 2.0);
    const double aspect = double(d.width) / double(d.height);
    const double nx = (x + 0.5) / d.width * 2.0 - 1.0;
    const double ny = 1.0 - (y + 0.5) / d.height * 2.0;
    return {glm::dvec3(d.camera.eye()),
            glm::normalize(-back + right * (nx * tan_half * aspect) + up * (ny * tan_half))};
}

// Where `ray` meets the horizontal plane y = plane_y: the distance along it.
inline double ray_plane_distance(const Ray& ray, double plane_y) {
    return (plane_y - ray.origin.y) / ray.direction.y;
}

// |a - b| in texels of a `size`-texel texture, modulo whole texture periods.
inline double wrapped_texels(double a, double b, int size) {
    const double d = a - b;
    return std::fabs(d - std::round(d)) * size;
}

}  // namespace parallax::testing
