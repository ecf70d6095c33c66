#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "core/error.hpp"
#include "core/parse.hpp"

namespace parallax {
namespace {

// The text as messages quote it. Built by append: g++ 12 warns falsely (-Wrestrict) on
// "'" + std::string(...).
std::string quoted(std::string_view text) {
    std::string q = "'";
    q.append(text).append("'");
    return q;
}

std::string error_of(auto&& call) {
    try {
        call();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(TryParseFloats, AcceptsWholeFieldsOnly) {
    EXPECT_EQ(try_parse_floats("30,35,3.2"), (std::vector<float>{30.0f, 35.0f, 3.2f}));
    EXPECT_EQ(try_parse_floats("-1e2"), (std::vector<float>{-100.0f}));
    EXPECT_EQ(try_parse_floats(".5,2."), (std::vector<float>{0.5f, 2.0f}));
    for (const char* bad : {"", ",", "1,", ",1", "1,,2", "1.5x", "x1", " 1", "1 ", "+1", "nan",
                            "inf", "-inf", "1e99", "0x10", "1;2"}) {
        EXPECT_FALSE(try_parse_floats(bad)) << "'" << bad << "'";
    }
}

TEST(ParseFloats, CountMustMatch) {
    EXPECT_EQ(parse_floats("1,2,3", "--x", 3), (std::vector<float>{1, 2, 3}));
    EXPECT_EQ(error_of([] { parse_floats("30,abc,3", "--camera", 3, "yaw,pitch,distance"); }),
              "--camera: expected 3 numbers 'yaw,pitch,distance', got '30,abc,3'");
    EXPECT_EQ(error_of([] { parse_floats("1,2", "--x", 3); }),
              "--x: expected 3 numbers comma-separated, got '1,2'");
    EXPECT_EQ(error_of([] { parse_floats("1,2,3,4", "--x", 3); }).rfind("--x: ", 0), 0u);
}

TEST(ParseSize, Accepts) {
    EXPECT_EQ(parse_size("1280x720"), std::make_pair(1280, 720));
    EXPECT_EQ(parse_size("1x1"), std::make_pair(1, 1));
    EXPECT_EQ(parse_size("16384x16384"), std::make_pair(16384, 16384));
}

TEST(ParseSize, RejectsWithFlag) {
    for (const char* bad :
         {"1920x", "x720", "0x720", "1280x0", "16385x10", "-1x720", "1280", "1280X720",
          "1280x720x3", "12.5x720", " 1280x720", "1280x720 ", "", "x", "99999999999x1", "a x b"}) {
        const std::string message = error_of([&] { parse_size(bad); });
        EXPECT_EQ(message.rfind("--size: expected 'WxH'", 0), 0u) << "'" << bad << "': " << message;
        EXPECT_NE(message.find(quoted(bad)), std::string::npos) << message;
    }
}

}  // namespace
}  // namespace parallax
