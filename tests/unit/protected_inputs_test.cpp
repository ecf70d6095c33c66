// ProtectedInputs recognises an input by filesystem identity, whatever the spelling of the
// output path: relative or absolute, through a symbolic or a hard link.
#include "core/protected_inputs.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "support/temp_dir.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;

class ProtectedInputsTest : public ::testing::Test {
  protected:
    testing::TempDir dir;
    ProtectedInputs inputs;

    void SetUp() override {
        std::ofstream(dir / "albedo.png") << "a";
        std::ofstream(dir / "other.png") << "a";
        inputs.add(dir / "albedo.png");
        inputs.add("");                   // an optional flag that was not given
        inputs.add(dir / "missing.png");  // cannot be overwritten, so not remembered
    }

    // The message of check's Error, or "" when it accepts `output`.
    std::string refusal(const fs::path& output) {
        try {
            inputs.check(output, "--out");
            return "";
        } catch (const Error& e) {
            return e.what();
        }
    }
};

TEST_F(ProtectedInputsTest, AnInputUnderAnySpellingIsRefusedNamingFlagAndFile) {
    fs::create_symlink(dir / "albedo.png", dir / "link.png");
    fs::create_hard_link(dir / "albedo.png", dir / "hard.png");
    for (const fs::path& output : {dir / "albedo.png", dir.path() / "." / "albedo.png",
                                   dir / "link.png", dir / "hard.png"}) {
        const std::string message = refusal(output);
        EXPECT_NE(message.find("--out: '" + output.string() + "' is the input file"),
                  std::string::npos)
            << output << ": " << message;
        EXPECT_NE(message.find("albedo.png"), std::string::npos) << message;
    }
}

TEST_F(ProtectedInputsTest, OtherAndNewFilesAreAccepted) {
    EXPECT_EQ(refusal(dir / "other.png"), "");  // same bytes, another file
    EXPECT_EQ(refusal(dir / "new.png"), "");
    EXPECT_EQ(refusal(dir / "missing.png"), "");
}

}  // namespace
}  // namespace parallax
