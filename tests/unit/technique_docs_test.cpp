// Drift guard between the technique registry (src/core/shared_code.cpp) and its documentation:
// every registry row has a row in the table of docs/techniques/README.md whose paper and data
// cells say what the row says, and a page that exists (docs/techniques/<name>.md for the
// techniques of the shared code); every row of that table is a registry technique. The table is
// written by hand (its other columns are prose), so this test is what keeps the two equal.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/techniques.hpp"
#include "support/text_file.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;

const fs::path kTechniqueDocs = fs::path(PARALLAX_SOURCE_DIR) / "docs" / "techniques";

std::string trim(const std::string& text) {
    const std::size_t first = text.find_first_not_of(' ');
    const std::size_t last = text.find_last_not_of(' ');
    return first == std::string::npos ? "" : text.substr(first, last - first + 1);
}

// "| a | b |" -> {"a", "b"}.
std::vector<std::string> cells(const std::string& line) {
    std::vector<std::string> out;
    std::size_t start = line.find('|') + 1;
    for (std::size_t bar = line.find('|', start); bar != std::string::npos;
         bar = line.find('|', start)) {
        out.push_back(trim(line.substr(start, bar - start)));
        start = bar + 1;
    }
    return out;
}

// The technique table's rows by technique name, each as column name -> cell.
using Table = std::map<std::string, std::map<std::string, std::string>>;

Table technique_table() {
    std::istringstream in(testing::read_text(kTechniqueDocs / "README.md"));
    std::vector<std::string> header;
    Table table;
    for (std::string line; std::getline(in, line);) {
        if (header.empty()) {
            if (line.starts_with("| name | idea | paper | data |")) {
                header = cells(line);
                std::getline(in, line);  // the |---| line
            }
            continue;
        }
        if (!line.starts_with("|")) {
            break;  // the table ends at its first line that is not a row
        }
        const std::vector<std::string> row = cells(line);
        EXPECT_EQ(row.size(), header.size()) << line;
        std::map<std::string, std::string> by_column;
        for (std::size_t i = 0; i < row.size() && i < header.size(); ++i) {
            by_column[header[i]] = row[i];
        }
        std::string name = by_column["name"];  // `name`
        if (name.size() >= 2 && name.front() == '`' && name.back() == '`') {
            name = name.substr(1, name.size() - 2);
        }
        table[name] = by_column;
    }
    EXPECT_FALSE(header.empty()) << "no '| name | idea | paper | data |' table in README.md";
    return table;
}

// The docs write the registry's "-" (nothing) as an en dash.
std::string as_documented(const char* registry_text) {
    const std::string text = registry_text;
    return text == "-" ? "–" : text;
}

// "[pom.md](pom.md)" -> "pom.md".
std::string link_target(const std::string& cell) {
    const std::size_t open = cell.find("](");
    const std::size_t close = cell.find(')', open);
    return open == std::string::npos || close == std::string::npos
               ? ""
               : cell.substr(open + 2, close - open - 2);
}

TEST(TechniqueDocs, EveryRegistryRowHasATableRowThatAgrees) {
    const Table table = technique_table();
    for (const TechniqueInfo& info : all_techniques()) {
        SCOPED_TRACE(info.name);
        const auto row = table.find(info.name);
        ASSERT_NE(row, table.end()) << "no row for `" << info.name << "` in README.md";
        EXPECT_EQ(row->second.at("paper"), as_documented(info.paper));
        EXPECT_EQ(row->second.at("data"), as_documented(info.data));
        const std::string page = link_target(row->second.at("page"));
        EXPECT_TRUE(fs::is_regular_file(kTechniqueDocs / page)) << page;
        if (info.shared_shader) {
            EXPECT_EQ(page, std::string(info.name) + ".md");
        }
    }
}

TEST(TechniqueDocs, EveryTableRowIsARegistryTechnique) {
    for (const auto& [name, row] : technique_table()) {
        EXPECT_NO_THROW(technique_from_name(name)) << name;
    }
}

}  // namespace
}  // namespace parallax
