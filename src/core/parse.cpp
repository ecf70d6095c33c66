#include "core/parse.hpp"

#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

#include "core/error.hpp"

namespace parallax {
namespace {

// One whole field: from_chars must consume every character (it accepts no leading space or '+').
std::optional<float> parse_float_field(std::string_view field) {
    float value = 0.0f;
    const char* end = field.data() + field.size();
    const auto [ptr, ec] = std::from_chars(field.data(), end, value, std::chars_format::general);
    if (field.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

std::optional<int> parse_int_field(std::string_view field) {
    int value = 0;
    const char* end = field.data() + field.size();
    const auto [ptr, ec] = std::from_chars(field.data(), end, value);
    if (field.empty() || ec != std::errc() || ptr != end) {
        return std::nullopt;
    }
    return value;
}

}  // namespace

std::optional<std::vector<float>> try_parse_floats(std::string_view text) {
    std::vector<float> values;
    for (;;) {
        const std::size_t comma = text.find(',');
        const std::optional<float> value = parse_float_field(text.substr(0, comma));
        if (!value) {
            return std::nullopt;
        }
        values.push_back(*value);
        if (comma == std::string_view::npos) {
            return values;
        }
        text.remove_prefix(comma + 1);
    }
}

std::vector<float> parse_floats(std::string_view text, std::string_view flag,
                                std::size_t expected_count, std::string_view form) {
    std::optional<std::vector<float>> values = try_parse_floats(text);
    if (!values || values->size() != expected_count) {
        std::string message(flag);
        message += ": expected " + std::to_string(expected_count) + " numbers ";
        if (form.empty()) {
            message += "comma-separated";
        } else {
            message.append("'").append(form).append("'");
        }
        message += ", got '" + std::string(text) + "'";
        throw Error(message);
    }
    return *values;
}

std::pair<int, int> parse_size(std::string_view text) {
    const std::size_t x = text.find('x');
    const std::optional<int> width = parse_int_field(text.substr(0, x));
    // No 'x' leaves the height field empty, which is rejected like any other empty field.
    const std::optional<int> height =
        parse_int_field(x == std::string_view::npos ? std::string_view() : text.substr(x + 1));
    const auto in_range = [](const std::optional<int>& side) {
        return side && *side >= 1 && *side <= kMaxImageSide;
    };
    if (!in_range(width) || !in_range(height)) {
        throw Error("--size: expected 'WxH' with W and H whole numbers in [1, " +
                    std::to_string(kMaxImageSide) + "], got '" + std::string(text) + "'");
    }
    return {*width, *height};
}

}  // namespace parallax
