#include "core/output_folder.hpp"

#include <algorithm>
#include <fstream>
#include <random>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/staged_files.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;

std::string quoted(const fs::path& path) {
    return fmt::format("'{}'", path.string());  // not "'" + ...: g++ 12 warns (-Wrestrict)
}

// "out/" -> "out", "" -> ".": the folder as a name with a parent.
fs::path normalized_folder(const fs::path& folder) {
    fs::path normal = folder.lexically_normal();
    if (!normal.has_filename()) {
        normal = normal.parent_path();
    }
    return normal.empty() ? fs::path(".") : normal;
}

fs::path manifest_path(const fs::path& folder, const std::string& command) {
    return folder / (".parallax-" + command + "-files.json");
}

// A manifest entry must stay inside the folder: a damaged or crafted manifest must never make
// the command remove a file elsewhere.
bool is_inside(const fs::path& relative) {
    if (relative.empty() || relative.is_absolute() || relative.lexically_normal() != relative) {
        return false;
    }
    return std::none_of(relative.begin(), relative.end(),
                        [](const fs::path& part) { return part == ".."; });
}

std::vector<fs::path> read_manifest(const fs::path& path, const std::string& flag) {
    std::ifstream in(path);
    const nlohmann::json json = nlohmann::json::parse(in, nullptr, false);
    const auto damaged = [&] {
        return Error(flag + ": the list of files written there, " + quoted(path) +
                     ", is damaged; remove it and the outputs it named, or choose another " + flag);
    };
    if (json.is_discarded() || !json.is_object() || !json.contains("files") ||
        !json["files"].is_array()) {
        throw damaged();
    }
    std::vector<fs::path> files;
    for (const nlohmann::json& entry : json["files"]) {
        if (!entry.is_string() || !is_inside(fs::path(entry.get<std::string>()))) {
            throw damaged();
        }
        files.emplace_back(entry.get<std::string>());
    }
    return files;
}

bool contains(const std::vector<fs::path>& files, const fs::path& file) {
    return std::find(files.begin(), files.end(), file) != files.end();
}

// Creates the folders between `folder` and `relative`'s parent that are missing, recording
// them so that a failed commit can remove them again.
void create_parents(const fs::path& folder, const fs::path& relative,
                    std::vector<fs::path>& created, const std::string& flag) {
    fs::path current = folder;
    for (const fs::path& part : relative.parent_path()) {
        current /= part;
        std::error_code error;
        if (fs::create_directory(current, error)) {
            created.push_back(current);
        } else if (error) {
            throw Error(flag + ": cannot create folder " + quoted(current) + ": " +
                        error.message());
        }
    }
}

// Removes `path`'s parent folders below `folder` that are empty now.
void remove_empty_parents(const fs::path& folder, fs::path path) {
    std::error_code error;
    for (path = path.parent_path(); path != folder && fs::is_empty(path, error) && !error;
         path = path.parent_path()) {
        fs::remove(path, error);
    }
}

}  // namespace

OutputFolder::OutputFolder(const fs::path& folder, const std::string& command,
                           const std::string& flag, ProtectedInputs inputs)
    : folder_(normalized_folder(folder)),
      command_(command),
      flag_(flag),
      inputs_(std::move(inputs)) {
    std::error_code error;
    const fs::file_status status = fs::status(folder_, error);
    if (fs::exists(status) && !fs::is_directory(status)) {
        throw Error(flag_ + ": " + quoted(folder_) + " is not a folder");
    }
    if (!fs::exists(status)) {
        const fs::path parent = folder_.has_parent_path() ? folder_.parent_path() : ".";
        if (!fs::is_directory(parent, error)) {
            throw Error(flag_ + ": parent folder " + quoted(parent) + " does not exist");
        }
        if (!fs::create_directory(folder_, error) && error) {
            throw Error(flag_ + ": cannot create folder " + quoted(folder_) + ": " +
                        error.message());
        }
        created_ = true;
    }
    const fs::path manifest = manifest_path(folder_, command_);
    try {
        has_manifest_ = fs::exists(manifest, error);
        if (has_manifest_) {
            owned_ = read_manifest(manifest, flag_);
        }
        std::random_device random;
        const fs::path staging =
            folder_ / fmt::format(".parallax-{}-staging-{:08x}", command_, random());
        if (!fs::create_directory(staging, error)) {
            throw Error(flag_ + ": cannot write in folder " + quoted(folder_) + ": " +
                        (error ? error.message() : "a staging folder of that name exists"));
        }
        staging_ = staging;
    } catch (...) {
        if (created_) {
            fs::remove(folder_, error);
        }
        throw;
    }
}

OutputFolder::~OutputFolder() {
    std::error_code ignored;
    if (!staging_.empty()) {
        fs::remove_all(staging_, ignored);
    }
    if (created_ && fs::is_empty(folder_, ignored)) {
        fs::remove(folder_, ignored);
    }
}

void OutputFolder::write(const fs::path& relative,
                         const std::function<void(const fs::path&)>& writer) const {
    const fs::path path = staging_ / relative;
    std::error_code error;
    fs::create_directories(path.parent_path(), error);
    try {
        if (error) {
            throw Error(error.message());
        }
        writer(path);
    } catch (const Error& e) {
        throw Error(flag_ + ": cannot write " + quoted(folder_ / relative) + ": " + e.what());
    }
}

void OutputFolder::adopt_unlisted(const std::vector<fs::path>& relative) {
    if (!has_manifest_) {
        owned_ = relative;
    }
}

void OutputFolder::check_free(const fs::path& relative) const {
    const fs::path target = folder_ / relative;
    fs::path current = folder_;
    std::error_code error;
    for (const fs::path& part : relative.parent_path()) {
        current /= part;
        const fs::file_status status = fs::symlink_status(current, error);
        if (fs::exists(status) && !fs::is_directory(status)) {
            throw Error(flag_ + ": " + quoted(current) + " is in the way of the output " +
                        quoted(target) + " (it is not a folder); not replacing it");
        }
    }
    const fs::file_status status = fs::symlink_status(target, error);
    if (fs::is_directory(status)) {
        throw Error(flag_ + ": " + quoted(target) + " is a folder, where parallax " + command_ +
                    " writes a file; not replacing it");
    }
    if (fs::exists(status) && !contains(owned_, relative)) {
        throw Error(flag_ + ": " + quoted(target) + " exists and was not written by parallax " +
                    command_ + "; not replacing it (move it away or choose another " + flag_ + ")");
    }
    inputs_.check(target, flag_);
}

void OutputFolder::write_manifest(const std::vector<fs::path>& files) const {
    nlohmann::json list = nlohmann::json::array();
    for (const fs::path& file : files) {
        list.push_back(file.generic_string());
    }
    const nlohmann::json manifest = {
        {"generator", "parallax " + command_},
        {"note", "files parallax " + command_ + " wrote here and may replace or remove"},
        {"files", list}};
    write_text_atomically(manifest_path(folder_, command_), manifest.dump(1) + "\n");
}

void OutputFolder::commit() {
    std::vector<fs::path> files;
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(staging_)) {
        if (entry.is_regular_file()) {
            files.push_back(entry.path().lexically_relative(staging_));
        }
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
        check_free(file);
    }
    // The manifest names the old and the new files until the commit is complete, so an
    // interrupted commit still knows every file it may have put there.
    std::vector<fs::path> both = owned_;
    for (const fs::path& file : files) {
        if (!contains(both, file)) {
            both.push_back(file);
        }
    }
    write_manifest(both);
    std::vector<fs::path> created;
    try {
        StagedFiles staged(Replace::existing, inputs_);
        for (const fs::path& file : files) {
            create_parents(folder_, file, created, flag_);
            staged.adopt(staging_ / file, folder_ / file, flag_);
        }
        staged.commit();
    } catch (...) {
        std::error_code ignored;
        for (auto folder = created.rbegin(); folder != created.rend(); ++folder) {
            fs::remove(*folder, ignored);
        }
        try {
            if (has_manifest_) {
                write_manifest(owned_);
            } else {
                fs::remove(manifest_path(folder_, command_), ignored);
            }
        } catch (const Error&) {
            // The commit's own error is the one to report. The wider list stays: it names
            // files that are not there, which a later run would take as its own.
        }
        throw;
    }
    for (const fs::path& old : owned_) {
        std::error_code error;
        const fs::path path = folder_ / old;
        if (!contains(files, old) && fs::is_regular_file(fs::symlink_status(path, error))) {
            fs::remove(path, error);
            remove_empty_parents(folder_, path);
        }
    }
    write_manifest(files);
    owned_ = files;
    has_manifest_ = true;
    created_ = false;  // the folder holds the output now
}

}  // namespace parallax
