// StagedFiles: a set of outputs appears together or not at all, a failure keeps the previous
// set whole, targets are checked before the work and again at the commit, and Replace::never
// refuses a target that appeared in between.
#include "core/staged_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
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

std::vector<std::string> folder_entries(const fs::path& folder) {
    std::vector<std::string> entries;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
        entries.push_back(entry.path().filename().string());
    }
    std::sort(entries.begin(), entries.end());
    return entries;
}

std::string error_of(const std::function<void()>& action) {
    try {
        action();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(StagedFiles, CommitMovesEverythingIntoPlaceAndLeavesNoTemporaries) {
    testing::TempDir dir;
    write_text(dir / "o.png", "old png");
    {
        StagedFiles staged(Replace::existing);
        const fs::path png = staged.add(dir / "o.png", "--out");
        const fs::path exr = staged.add(dir / "o.exr", "--aov");
        EXPECT_EQ(png.parent_path(), dir.path());
        EXPECT_EQ(exr.extension(), ".exr");
        EXPECT_EQ(read_text(dir / "o.png"), "old png");  // untouched until the commit
        write_text(png, "new png");
        write_text(exr, "new exr");
        staged.commit();
    }
    EXPECT_EQ(read_text(dir / "o.png"), "new png");
    EXPECT_EQ(read_text(dir / "o.exr"), "new exr");
    EXPECT_EQ(folder_entries(dir.path()), (std::vector<std::string>{"o.exr", "o.png"}));
}

TEST(StagedFiles, AnUncommittedSetLeavesThePreviousFilesAndNoTemporaries) {
    testing::TempDir dir;
    write_text(dir / "o.png", "old png");
    write_text(dir / "o.json", "old json");
    {
        StagedFiles staged(Replace::existing);
        write_text(staged.add(dir / "o.png", "--out"), "new png");
        staged.add(dir / "o.json", "--out");  // its writer fails: no commit
    }
    EXPECT_EQ(read_text(dir / "o.png"), "old png");
    EXPECT_EQ(read_text(dir / "o.json"), "old json");
    EXPECT_EQ(folder_entries(dir.path()), (std::vector<std::string>{"o.json", "o.png"}));
}

TEST(StagedFiles, AFailedMoveDuringTheCommitPutsTheEarlierFilesBack) {
    testing::TempDir dir;
    write_text(dir / "o.png", "old png");
    write_text(dir / "o.exr", "old exr");
    StagedFiles staged(Replace::existing);
    write_text(staged.add(dir / "o.png", "--out"), "new png");
    const fs::path exr = staged.add(dir / "o.exr", "--aov");
    fs::remove(exr);  // the second move fails, after the first one was done
    EXPECT_NE(error_of([&] { staged.commit(); }).find("--aov"), std::string::npos);
    EXPECT_EQ(read_text(dir / "o.png"), "old png");
    EXPECT_EQ(read_text(dir / "o.exr"), "old exr");
    EXPECT_EQ(folder_entries(dir.path()), (std::vector<std::string>{"o.exr", "o.png"}));
}

TEST(StagedFiles, BadTargetsAreRefusedWhenAdded) {
    testing::TempDir dir;
    fs::create_directory(dir / "folder.exr");
    write_text(dir / "input.png", "input");
    ProtectedInputs inputs;
    inputs.add(dir / "input.png");
    StagedFiles staged(Replace::existing, inputs);
    EXPECT_NE(error_of([&] {
                  staged.add(dir / "folder.exr", "--aov");
              }).find("--aov: '" + (dir / "folder.exr").string() + "' is a folder"),
              std::string::npos);
    EXPECT_NE(error_of([&] { staged.add(dir / "input.png", "--out"); }).find("input file"),
              std::string::npos);
    EXPECT_NE(error_of([&] { staged.add(dir / "no" / "o.png", "--out"); }).find("does not exist"),
              std::string::npos);
    EXPECT_EQ(folder_entries(dir.path()), (std::vector<std::string>{"folder.exr", "input.png"}));
}

TEST(StagedFiles, NeverReplaceRefusesAnExistingTargetAtOnce) {
    testing::TempDir dir;
    write_text(dir / "t.vdm", "theirs");
    StagedFiles staged(Replace::never);
    const std::string message = error_of([&] { staged.add(dir / "t.vdm", "--out"); });
    EXPECT_NE(message.find("exists (use --force"), std::string::npos) << message;
    EXPECT_EQ(read_text(dir / "t.vdm"), "theirs");
}

TEST(StagedFiles, NeverReplaceRefusesATargetThatAppearedBeforeTheCommit) {
    testing::TempDir dir;
    {
        StagedFiles staged(Replace::never);
        write_text(staged.add(dir / "t.vdm", "--out"), "ours");
        write_text(dir / "t.vdm", "theirs");  // another bake finished first
        const std::string message = error_of([&] { staged.commit(); });
        EXPECT_NE(message.find("--out: '" + (dir / "t.vdm").string() + "'"), std::string::npos)
            << message;
    }
    EXPECT_EQ(read_text(dir / "t.vdm"), "theirs");
    EXPECT_EQ(folder_entries(dir.path()), std::vector<std::string>{"t.vdm"});
}

}  // namespace
}  // namespace parallax
