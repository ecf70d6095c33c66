// OutputFolder: a command only ever replaces or removes the files it wrote into a folder
// itself; everything else there is kept, and a foreign file in the way is an error.
#include "core/output_folder.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

#include "core/error.hpp"
#include "support/temp_dir.hpp"
#include "support/text_file.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::write_text;

// One run of a command writing `files` (relative names) into `folder`.
void run(const fs::path& folder, const std::vector<std::string>& files, const std::string& text) {
    OutputFolder output(folder, "test", "--out-dir");
    for (const std::string& file : files) {
        write_text(output.staging() / file, text);
    }
    output.commit();
}

std::string error_of(const std::function<void()>& action) {
    try {
        action();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(OutputFolder, ARerunReplacesAndRemovesOnlyItsOwnFiles) {
    testing::TempDir dir;
    const fs::path out = dir / "out";
    run(out, {"results.csv", "report/index.html", "report/anim/a.webp"}, "first");
    write_text(out / "mine" / "notes.txt", "precious");   // the user's folder
    write_text(out / "report" / "mine.png", "precious");  // the user's file among ours
    run(out, {"results.csv", "report/index.html"}, "second");
    EXPECT_EQ(read_text(out / "results.csv"), "second");
    EXPECT_EQ(read_text(out / "report" / "index.html"), "second");
    EXPECT_FALSE(fs::exists(out / "report" / "anim")) << "the old run's file and its folder";
    EXPECT_EQ(read_text(out / "mine" / "notes.txt"), "precious");
    EXPECT_EQ(read_text(out / "report" / "mine.png"), "precious");
}

TEST(OutputFolder, AFileItDidNotWriteIsNeverReplaced) {
    testing::TempDir dir;
    const fs::path out = dir / "out";
    write_text(out / "results.csv", "the user's");
    const std::string message = error_of([&] { run(out, {"results.csv"}, "ours"); });
    EXPECT_NE(message.find("--out-dir: '" + (out / "results.csv").string() +
                           "' exists and was not written by parallax test"),
              std::string::npos)
        << message;
    EXPECT_EQ(read_text(out / "results.csv"), "the user's");
    EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1)
        << "no staging folder or list left behind";
}

TEST(OutputFolder, AnotherCommandsFilesAreForeignToo) {
    testing::TempDir dir;
    run(dir / "out", {"index.html"}, "test's");
    OutputFolder other(dir / "out", "other", "--out-dir");
    EXPECT_NE(error_of([&] { other.check_free("index.html"); }).find("not written by"),
              std::string::npos);
    EXPECT_EQ(error_of([&] { other.check_free("report/index.html"); }), "");
}

TEST(OutputFolder, AFailedRunLeavesNothingAndTheFolderOnlyIfItExisted) {
    testing::TempDir dir;
    { OutputFolder output(dir / "new", "test", "--out-dir"); }  // no commit
    EXPECT_FALSE(fs::exists(dir / "new"));
    run(dir / "old", {"a.png"}, "first");
    {
        OutputFolder output(dir / "old", "test", "--out-dir");
        write_text(output.staging() / "a.png", "second");
    }
    EXPECT_EQ(read_text(dir / "old" / "a.png"), "first");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir / "old"), fs::directory_iterator()), 2)
        << "a.png and the list of files, no staging folder";
}

TEST(OutputFolder, BadFoldersAreOneLineErrorsNamingFlagAndPath) {
    testing::TempDir dir;
    write_text(dir / "file", "x");
    EXPECT_NE(error_of([&] {
                  OutputFolder(dir / "file", "test", "--out-dir");
              }).find("--out-dir: '" + (dir / "file").string() + "' is not a folder"),
              std::string::npos);
    EXPECT_NE(error_of([&] {
                  OutputFolder(dir / "no" / "out", "test", "--out-dir");
              }).find("--out-dir: parent folder"),
              std::string::npos);
}

TEST(OutputFolder, ADamagedListNeverRemovesFilesOutsideTheFolder) {
    testing::TempDir dir;
    write_text(dir / "outside.txt", "precious");
    write_text(dir / "out" / ".parallax-test-files.json", R"({"files":["../outside.txt"]})");
    EXPECT_NE(error_of([&] { run(dir / "out", {"a.png"}, "x"); }).find("damaged"),
              std::string::npos);
    EXPECT_EQ(read_text(dir / "outside.txt"), "precious");
}

}  // namespace
}  // namespace parallax
