// Strict parsers for command-line values. A value is accepted only when all of it is understood,
// so "1.5x" or "30,,3" is an Error naming the flag instead of a silently truncated number.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

namespace parallax {

// The largest image side --size accepts (GL's usual GL_MAX_TEXTURE_SIZE / viewport limit).
inline constexpr int kMaxImageSide = 16384;

// Comma-separated finite floats in std::from_chars' general format, e.g. "30,-35,3.2e0".
// nullopt when any field is empty, has anything after its number (spaces included), is NaN or
// infinite, or is out of float range.
std::optional<std::vector<float>> try_parse_floats(std::string_view text);

// Exactly `expected_count` such floats; otherwise throws Error
// "<flag>: expected <n> numbers '<form>', got '<text>'" (form defaults to "comma-separated").
std::vector<float> parse_floats(std::string_view text, std::string_view flag,
                                std::size_t expected_count, std::string_view form = {});

// "--size WxH" (lower-case x): width and height, whole numbers in [1, kMaxImageSide].
std::pair<int, int> parse_size(std::string_view text);

}  // namespace parallax
