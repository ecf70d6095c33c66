// Text for HTML pages the tools write (gallery, compare report).
#pragma once

#include <string>

namespace parallax {

// `text` with the characters HTML gives meaning to (< > & ") escaped, for element text and
// double-quoted attribute values.
inline std::string html_escape(const std::string& text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '&':
                out += "&amp;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

}  // namespace parallax
