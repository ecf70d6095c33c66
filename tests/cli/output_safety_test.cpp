// Nothing lost, nothing overwritten (issue 15, items 1-5; docs/reliability.md): folder commands
// keep what they did not write, inputs named anywhere are never outputs, a failed re-render
// keeps the previous complete set, a bake never replaces a file that appeared while it ran, and
// a failed gallery leaves no partial output. Full disks and read-only folders are real (a tiny
// tmpfs); those tests skip where mounting is not allowed.
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "core/image_io.hpp"
#include "support/run_cli.hpp"
#include "support/tiny_disk.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::read_text;
using testing::run_cli;
using testing::TempDir;
using testing::TinyDisk;

const std::string kTinyCompare =
    "compare --techniques none,pom --materials bricks --meshes plane --elevations 30 "
    "--layers 8 --size 64x36 --material-size 32";
const std::string kTinyGallery = "gallery --techniques none,pom --size 32x24 --material-size 32";
const std::string kSmallTable =
    "--material-size 64 --table-size 32 --polar 4 --azimuths 8 --curvatures 4 --rank 8 "
    "--silhouette-rank 4";

void expect_one_line_naming(const CliResult& r, const std::string& what) {
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << "does not name " << what << ": " << r.err;
}

// Every file and folder under `folder`, relative, sorted.
std::vector<std::string> tree(const fs::path& folder) {
    std::vector<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
        names.push_back(entry.path().lexically_relative(folder).string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

// Item 1: a folder command removes only what it wrote itself; the README's own layout (compare
// into out/, a gallery in out/torus, the user's out/mine) survives a re-run.
TEST(OutputSafety, CompareRerunKeepsWhatItDidNotWrite) {
    TempDir dir;
    const fs::path out = dir / "out";
    ASSERT_EQ(run_cli(kTinyCompare + " --animation-frames 2 --out-dir " + out.string()).exit_code,
              0);
    const CliResult gallery = run_cli(kTinyGallery + " --out-dir " + (out / "torus").string());
    ASSERT_EQ(gallery.exit_code, 0) << gallery.err;
    fs::create_directory(out / "mine");
    std::ofstream(out / "mine" / "notes.txt") << "precious";
    const std::string old_anim = (out / "report" / "anim" / "truth.webp").string();
    ASSERT_TRUE(fs::exists(old_anim));

    const CliResult again =
        run_cli(kTinyCompare + " --animation-frames 0 --out-dir " + out.string());
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_EQ(read_text(out / "mine" / "notes.txt"), "precious");
    EXPECT_TRUE(fs::exists(out / "torus" / "index.html"));
    EXPECT_TRUE(fs::exists(out / "torus" / "pom.png"));
    EXPECT_TRUE(fs::exists(out / "report" / "index.html"));
    EXPECT_FALSE(fs::exists(old_anim)) << "the earlier compare's own file was not removed";
}

TEST(OutputSafety, CompareNeverReplacesAFileItDidNotWrite) {
    TempDir dir;
    fs::create_directory(dir / "out");
    std::ofstream(dir / "out" / "results.csv") << "the user's";
    const CliResult r = run_cli(kTinyCompare + " --out-dir " + (dir / "out").string());
    expect_one_line_naming(r, "--out-dir: '" + (dir / "out" / "results.csv").string() + "'");
    EXPECT_EQ(read_text(dir / "out" / "results.csv"), "the user's");
    EXPECT_EQ(tree(dir / "out"), std::vector<std::string>{"results.csv"});
}

// Item 2: inputs named inside a scene file are protected like those on the command line,
// compared by identity (here spelled differently from the output).
class SceneInputs : public ::testing::Test {
  protected:
    TempDir dir;
    fs::path scene = dir / "s.json";

    void write_scene(const std::string& albedo, const std::string& height = "") {
        std::ofstream(scene) << R"({"material":{"albedo":")" + albedo + R"(","height":")" + height +
                                    R"("},"size":[32,16]})";
    }
    void expect_refused(const std::string& output_flags, const fs::path& input) {
        const std::string before = read_text(input);
        const CliResult r = run_cli("render --scene " + scene.string() + " " + output_flags);
        expect_one_line_naming(r, "input");
        EXPECT_TRUE(read_text(input) == before) << input << " was overwritten";
    }
};

TEST_F(SceneInputs, AlbedoHeightExrAndTheSceneFileAreNeverOverwritten) {
    save_png(dir / "m.png", ImageF(16, 16, 4, 0.25f));
    write_scene((dir.path() / "." / "m.png").string());
    expect_refused("--out " + (dir / "m.png").string(), dir / "m.png");

    save_png(dir / "a.png", ImageF(16, 16, 3, 0.5f));
    save_png(dir / "h.png", ImageF(16, 16, 1, 0.5f));
    write_scene((dir / "a.png").string(), (dir.path() / "." / "h.png").string());
    expect_refused("--out " + (dir / "h.png").string(), dir / "h.png");

    save_exr(dir / "e.exr", 16, 16,
             {{"R", std::vector<float>(256, 0.5f)},
              {"G", std::vector<float>(256, 0.5f)},
              {"B", std::vector<float>(256, 0.5f)},
              {"A", std::vector<float>(256, 0.5f)}});
    write_scene((dir.path() / "." / "e.exr").string());
    expect_refused("--out " + (dir / "e.png").string(), dir / "e.exr");  // the AOV's name

    write_scene((dir / "a.png").string());
    expect_refused("--out " + (dir / "s.png").string(), scene);  // the sidecar's name
}

// Item 3: a failed re-render leaves the previous complete set, never a mix.
class ReRender : public ::testing::Test {
  protected:
    std::map<std::string, std::string> good_set(const fs::path& folder) {
        std::map<std::string, std::string> set;
        for (const char* name : {"o.png", "o.exr", "o.json"}) {
            set[name] = read_text(folder / name);
        }
        return set;
    }
};

TEST_F(ReRender, AFailedReRenderKeepsThePreviousSet) {
    TempDir dir;
    const std::string out = (dir / "o.png").string();
    ASSERT_EQ(run_cli("render --size 32x16 --material-size 32 --out " + out).exit_code, 0);
    const auto before = good_set(dir.path());
    fs::create_directory(dir / "d.exr");
    const CliResult r = run_cli("render --size 32x16 --material-size 32 --technique none --out " +
                                out + " --aov " + (dir / "d.exr").string());
    expect_one_line_naming(r, "--aov");
    EXPECT_EQ(good_set(dir.path()), before);
    EXPECT_EQ(tree(dir.path()), (std::vector<std::string>{"d.exr", "o.exr", "o.json", "o.png"}));
}

TEST_F(ReRender, AFullDiskDuringTheExrKeepsThePreviousSet) {
    TinyDisk disk("size=512k");
    if (!disk.mounted()) {
        GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
    }
    const std::string render =
        "render --size 64x40 --material-size 32 --out " + (disk / "o.png").string();
    ASSERT_EQ(run_cli(render).exit_code, 0);
    const auto before = good_set(disk.path());
    ASSERT_GT(before.at("o.exr").size(), 4096u) << "the EXR must need more than one page";
    // Room for the new PNG (the same frame, so the same size) and one page: the EXR fails.
    disk.fill_leaving((before.at("o.png").size() + 4095) / 4096 + 1);
    const CliResult r = run_cli(render);
    expect_one_line_naming(r, "--aov: cannot write '" + (disk / "o.exr").string() + "'");
    EXPECT_EQ(good_set(disk.path()), before);
    EXPECT_EQ(tree(disk.path()), (std::vector<std::string>{".filler", "o.exr", "o.json", "o.png"}));
}

// Item 4: a bake checks its output before the bake and never replaces, at its commit, a file
// that appeared meanwhile: of two bakes to one path, exactly one succeeds.
TEST(BakeOutput, TwoBakesToOnePathOneWins) {
    TempDir dir;
    const fs::path table = dir / "t.vdm";
    const std::string bake =
        std::string(PARALLAX_CLI) + " bake vdm " + kSmallTable + " --out " + table.string();
    const std::string command = "(" + bake + " >/dev/null 2>" + (dir / "e1").string() +
                                "; echo $? >" + (dir / "rc1").string() + ") & (" + bake +
                                " >/dev/null 2>" + (dir / "e2").string() + "; echo $? >" +
                                (dir / "rc2").string() + "); wait";
    ASSERT_EQ(std::system(command.c_str()), 0);
    const std::string rc1 = read_text(dir / "rc1"), rc2 = read_text(dir / "rc2");
    EXPECT_EQ(std::set<std::string>({rc1, rc2}), (std::set<std::string>{"0\n", "1\n"}))
        << "exit codes " << rc1 << rc2;
    const std::string err = read_text(dir / (rc1 == "1\n" ? "e1" : "e2"));
    EXPECT_NE(err.find("--out: '" + table.string() + "'"), std::string::npos) << err;
    EXPECT_NE(err.find("--force"), std::string::npos) << err;
    EXPECT_EQ(tree(dir.path()), (std::vector<std::string>{"e1", "e2", "rc1", "rc2", "t.vdm"}));
}

TEST(BakeOutput, AnUnwritableFolderFailsBeforeTheBake) {
    TinyDisk disk("ro,size=64k");
    if (!disk.mounted()) {
        GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
    }
    const auto start = std::chrono::steady_clock::now();
    // The default layout takes many seconds to bake; the check must come first.
    const CliResult r = run_cli("bake vdm --material-size 64 --out " + (disk / "t.vdm").string());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    expect_one_line_naming(r, "--out: cannot write in folder '" + disk.path().string() + "'");
    EXPECT_LT(seconds, 3.0) << "the folder was checked only after the bake";
}

// Item 5: a gallery that fails leaves no partial output, keeps an earlier gallery whole, and
// names the flag and path of a bad --out-dir.
class GalleryOutput : public ::testing::Test {
  protected:
    TempDir dir;
    fs::path gallery = dir / "g";
};

TEST_F(GalleryOutput, ABadVdmTableLeavesNothing) {
    std::ofstream(dir / "junk.vdm") << "not a table, but long enough to hold a header of one..";
    const CliResult r = run_cli(
        "gallery --techniques none,vdm --size 32x24 --material-size 32 "
        "--vdm-table " +
        (dir / "junk.vdm").string() + " --out-dir " + gallery.string());
    expect_one_line_naming(r, "junk.vdm");
    EXPECT_FALSE(fs::exists(gallery)) << "partial output left";
}

TEST_F(GalleryOutput, AnInputCollisionIsFoundBeforeAnythingIsWritten) {
    ASSERT_EQ(run_cli(kTinyGallery + " --out-dir " + gallery.string()).exit_code, 0);
    const std::vector<std::string> files = tree(gallery);
    const std::string none = read_text(gallery / "none.png");
    // pom.png, an output of this gallery, is the material of the next: refused before
    // none.png (rendered first, from another material) is replaced.
    // (Without --material-size, which a file material refuses: it has its own size.)
    const CliResult r = run_cli("gallery --techniques none,pom --size 32x24 --material " +
                                (gallery / "pom.png").string() + " --out-dir " + gallery.string());
    expect_one_line_naming(r, "input");
    EXPECT_EQ(read_text(gallery / "none.png"), none);
    EXPECT_EQ(tree(gallery), files);
}

TEST_F(GalleryOutput, AFileOrUnwritableOutDirIsAClearError) {
    std::ofstream(dir / "file") << "x";
    CliResult r = run_cli(kTinyGallery + " --out-dir " + (dir / "file").string());
    expect_one_line_naming(r, "--out-dir: '" + (dir / "file").string() + "' is not a folder");
    EXPECT_EQ(read_text(dir / "file"), "x");

    TinyDisk disk("ro,size=64k");
    if (!disk.mounted()) {
        GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
    }
    r = run_cli(kTinyGallery + " --out-dir " + disk.path().string());
    expect_one_line_naming(r, "--out-dir: cannot write in folder '" + disk.path().string() + "'");
}

TEST_F(GalleryOutput, AFullDiskFailsWithoutCommittingAnything) {
    // What one gallery takes, page by page, on a roomy disk.
    TinyDisk roomy("size=1m");
    if (!roomy.mounted()) {
        GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
    }
    const std::string command = "gallery --techniques none --size 32x24 --material-size 32";
    ASSERT_EQ(run_cli(command + " --out-dir " + (roomy / "g").string()).exit_code, 0);
    std::uintmax_t pages = 0;
    for (const auto& entry : fs::recursive_directory_iterator(roomy / "g")) {
        if (entry.is_regular_file() && entry.path().filename() != "index.html") {
            pages += (entry.file_size() + 4095) / 4096;
        }
    }
    // Room for everything but the index: the last file written fails.
    TinyDisk disk("size=1m");
    ASSERT_TRUE(disk.mounted());
    disk.fill_leaving(pages - 1);
    const CliResult r = run_cli(command + " --out-dir " + (disk / "g").string());
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.out.find("wrote"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(disk / "g")) << "partial output left";
}

}  // namespace
}  // namespace parallax
