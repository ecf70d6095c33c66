// The module graph of docs/architecture.md, checked on the #include lines of src/: a module may
// include its own headers and those of the modules below it. The build's link checks
// (parallax_<module>_links) catch a call across a missing edge; this catches what links without
// a trace (a constant, a struct's fields, a forward declaration's header).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "support/text_file.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;

// Each module and the modules it may include (src/CMakeLists.txt links the same).
const std::map<std::string, std::set<std::string>> kMayInclude = {
    {"core", {}},
    {"embree", {"core"}},
    {"bake", {"core", "embree"}},
    {"cpu", {"core"}},
    {"truth", {"core", "cpu", "embree"}},
    {"gpu", {"core"}},
    {"eval", {"core", "bake", "cpu", "gpu", "truth"}},
    {"export", {"core"}},
};

TEST(Layering, EveryModuleIncludesOnlyTheModulesBelowIt) {
    const fs::path src = fs::path(PARALLAX_SOURCE_DIR) / "src";
    const std::regex include(R"re(^#include "([a-z]+)/[^"]+")re");
    int files = 0;
    for (const auto& [module, allowed] : kMayInclude) {
        ASSERT_TRUE(fs::is_directory(src / module)) << module;
        for (const auto& entry : fs::directory_iterator(src / module)) {
            ++files;
            std::istringstream lines(testing::read_text(entry.path()));
            std::string line;
            while (std::getline(lines, line)) {
                std::smatch m;
                if (std::regex_search(line, m, include) && kMayInclude.count(m[1].str()) &&
                    m[1].str() != module) {
                    EXPECT_TRUE(allowed.count(m[1].str()))
                        << entry.path().string() << " includes " << line << ": " << module
                        << " may not depend on " << m[1].str() << " (docs/architecture.md)";
                }
            }
        }
    }
    // Every module folder is in the table, so a new one cannot slip past the check.
    for (const auto& entry : fs::directory_iterator(src)) {
        if (entry.is_directory()) {
            EXPECT_TRUE(kMayInclude.count(entry.path().filename().string()))
                << entry.path() << " is a module this test does not know";
        }
    }
    EXPECT_GT(files, 100);  // the walk really saw the sources
}

}  // namespace
}  // namespace parallax
