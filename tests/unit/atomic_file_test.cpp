#include "core/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "support/temp_dir.hpp"
#include "support/text_file.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::write_text;

std::vector<fs::path> folder_entries(const fs::path& folder) {
    std::vector<fs::path> entries;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
        entries.push_back(entry.path().filename());
    }
    return entries;
}

TEST(AtomicFile, WritesTheTargetAndLeavesNothingElse) {
    testing::TempDir dir;
    write_file_atomically(dir / "out.txt",
                          [](const fs::path& temporary) { write_text(temporary, "content"); });
    EXPECT_EQ(read_text(dir / "out.txt"), "content");
    EXPECT_EQ(folder_entries(dir.path()), std::vector<fs::path>{"out.txt"});
}

TEST(AtomicFile, TemporaryIsHiddenInTheSameFolderAndKeepsTheExtension) {
    testing::TempDir dir;
    fs::path seen;
    write_file_atomically(dir / "picture.png", [&](const fs::path& temporary) {
        seen = temporary;
        EXPECT_FALSE(fs::exists(dir / "picture.png"));  // the target appears only at the end
        write_text(temporary, "x");
    });
    EXPECT_EQ(seen.parent_path(), dir.path());
    EXPECT_EQ(seen.extension(), ".png");
    EXPECT_EQ(seen.filename().string().front(), '.');
    EXPECT_NE(seen.filename(), "picture.png");
}

TEST(AtomicFile, ReplacesAnExistingTarget) {
    testing::TempDir dir;
    write_text(dir / "out.txt", "old");
    write_file_atomically(dir / "out.txt",
                          [](const fs::path& temporary) { write_text(temporary, "new"); });
    EXPECT_EQ(read_text(dir / "out.txt"), "new");
    EXPECT_EQ(folder_entries(dir.path()).size(), 1u);
}

TEST(AtomicFile, FailedWriteLeavesNoFileAndRethrows) {
    testing::TempDir dir;
    const auto failing = [](const fs::path& temporary) {
        write_text(temporary, "partial");
        throw std::runtime_error("writer failed");
    };
    EXPECT_THROW(write_file_atomically(dir / "out.exr", failing), std::runtime_error);
    EXPECT_TRUE(folder_entries(dir.path()).empty());
}

TEST(AtomicFile, FailedWriteKeepsAnExistingTarget) {
    testing::TempDir dir;
    write_text(dir / "out.txt", "old");
    EXPECT_THROW(write_file_atomically(dir / "out.txt",
                                       [](const fs::path& temporary) {
                                           write_text(temporary, "partial");
                                           throw Error("writer failed");
                                       }),
                 Error);
    EXPECT_EQ(read_text(dir / "out.txt"), "old");
    EXPECT_EQ(folder_entries(dir.path()).size(), 1u);
}

TEST(AtomicFile, MissingFolderIsAnErrorNamingFolderAndFile) {
    testing::TempDir dir;
    const fs::path target = dir / "missing" / "out.png";
    bool called = false;
    try {
        write_file_atomically(target, [&](const fs::path&) { called = true; });
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("output folder '" + (dir / "missing").string() + "' does not exist"),
                  std::string::npos)
            << message;
        EXPECT_NE(message.find(target.string()), std::string::npos) << message;
    }
    EXPECT_FALSE(called);
    EXPECT_TRUE(folder_entries(dir.path()).empty());
}

TEST(AtomicFile, WriteTextWritesEveryByte) {
    testing::TempDir dir;
    write_text_atomically(dir / "index.html", "<p>hello</p>\n");
    EXPECT_EQ(read_text(dir / "index.html"), "<p>hello</p>\n");
    EXPECT_EQ(folder_entries(dir.path()).size(), 1u);
}

}  // namespace
}  // namespace parallax
