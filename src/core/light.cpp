#include "core/light.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/parse.hpp"
#include "core/shared_code.hpp"

namespace parallax {
namespace {

[[noreturn]] void fail(std::string_view text, const char* what) {
    throw Error(std::string("--light: ") + what +
                " 'dir:x,y,z[,intensity]' or 'point:x,y,z[,intensity]', got '" + std::string(text) +
                "'");
}

}  // namespace

shader::LightParams light_params(const Light& light) {
    shader::LightParams p;
    p.kind = light.kind == Light::Kind::point ? shader::LIGHT_POINT : shader::LIGHT_DIRECTIONAL;
    p.vector = light.vector;
    p.radiance = light.color * light.intensity;
    p.angular_radius =
        light.kind == Light::Kind::directional ? glm::radians(light.angular_radius_deg) : 0.0f;
    return p;
}

glm::vec3 direction_to_light(const Light& light, glm::vec3 point) {
    return shader::light_direction(light_params(light), point);
}

glm::vec3 radiance_at(const Light& light, glm::vec3 point) {
    return shader::light_radiance(light_params(light), point);
}

std::optional<glm::vec3> unit_direction(glm::vec3 v) {
    const float largest = glm::max(glm::abs(v.x), glm::max(glm::abs(v.y), glm::abs(v.z)));
    if (!(largest > 0.0f) || !std::isfinite(largest)) {
        return std::nullopt;
    }
    return glm::normalize(v / largest);
}

Light parse_light(std::string_view text) {
    Light light;
    std::string_view numbers;
    if (text.starts_with("dir:")) {
        light.kind = Light::Kind::directional;
        numbers = text.substr(4);
    } else if (text.starts_with("point:")) {
        light.kind = Light::Kind::point;
        numbers = text.substr(6);
    } else {
        fail(text, "expected");
    }
    const std::optional<std::vector<float>> values = try_parse_floats(numbers);
    if (!values || (values->size() != 3 && values->size() != 4)) {
        fail(text, "expected 3 or 4 numbers:");
    }
    const glm::vec3 vector((*values)[0], (*values)[1], (*values)[2]);
    if (values->size() == 4) {
        light.intensity = (*values)[3];
    }
    if (light.intensity < 0.0f) {
        fail(text, "expected intensity >= 0 in");
    }
    if (light.kind == Light::Kind::directional) {
        const std::optional<glm::vec3> direction = unit_direction(vector);
        if (!direction) {
            fail(text, "expected a nonzero direction in");
        }
        light.vector = *direction;
    } else {
        light.vector = vector;
    }
    return light;
}

}  // namespace parallax
