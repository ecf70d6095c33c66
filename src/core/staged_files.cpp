#include "core/staged_files.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;

fs::path folder_of(const fs::path& target) {
    return target.parent_path().empty() ? fs::path(".") : target.parent_path();
}

std::string quoted(const fs::path& path) {
    return fmt::format("'{}'", path.string());  // not "'" + ...: g++ 12 warns (-Wrestrict)
}

// Moves `from` to `to` unless `to` exists, atomically: renameat2(RENAME_NOREPLACE), or on a
// file system without it link() (which fails on an existing name as well) and unlink().
// Returns false when `to` exists; throws on any other failure.
bool move_without_replacing(const fs::path& from, const fs::path& to, const std::string& flag) {
    if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) {
        return true;
    }
    if (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP) {
        if (::link(from.c_str(), to.c_str()) == 0) {
            ::unlink(from.c_str());
            return true;
        }
    }
    if (errno == EEXIST) {
        return false;
    }
    throw Error(flag + ": cannot write " + quoted(to) + ": " + std::strerror(errno));
}

// One target's move into place, undone by undo() in reverse order if a later one fails.
struct Move {
    fs::path target;
    fs::path backup;  // the previous target, kept until the whole set is in place; empty: none

    void undo() const {
        std::error_code ignored;
        if (backup.empty()) {
            fs::remove(target, ignored);
        } else if (fs::equivalent(backup, target, ignored)) {
            fs::remove(backup, ignored);  // the new file never arrived (rename() would no-op)
        } else {
            fs::rename(backup, target, ignored);
        }
    }
};

// Keeps the current `target` under a hidden name, as a second link where the file system has
// hard links, so that the target never goes missing while the new file replaces it.
fs::path keep_previous(const fs::path& target, const std::string& flag) {
    const fs::path backup = temporary_path_for(target);
    if (::link(target.c_str(), backup.c_str()) == 0) {
        return backup;
    }
    std::error_code error;
    fs::rename(target, backup, error);
    if (error) {
        throw Error(flag + ": cannot replace " + quoted(target) + ": " + error.message());
    }
    return backup;
}

}  // namespace

StagedFiles::StagedFiles(Replace replace, ProtectedInputs inputs)
    : replace_(replace), inputs_(std::move(inputs)) {}

StagedFiles::~StagedFiles() {
    if (committed_) {
        return;
    }
    for (const Entry& entry : entries_) {
        if (entry.temporary) {
            std::error_code ignored;
            fs::remove(entry.written, ignored);
        }
    }
}

void StagedFiles::check(const fs::path& target, const std::string& flag) const {
    std::error_code error;
    const fs::path folder = folder_of(target);
    if (!fs::is_directory(folder, error)) {
        throw Error(flag + ": output folder " + quoted(folder) + " does not exist");
    }
    const fs::file_status status = fs::symlink_status(target, error);
    if (fs::is_directory(status)) {
        throw Error(flag + ": " + quoted(target) + " is a folder; expected a file name");
    }
    if (replace_ == Replace::never && fs::exists(status)) {
        throw Error(flag + ": " + quoted(target) + " exists (use --force to replace it)");
    }
    inputs_.check(target, flag);
}

fs::path StagedFiles::add(const fs::path& target, const std::string& flag) {
    check(target, flag);
    const fs::path temporary = temporary_path_for(target);
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) {
        throw Error(flag + ": cannot write in folder " + quoted(folder_of(target)) + ": " +
                    std::strerror(errno));
    }
    ::close(fd);
    entries_.push_back({temporary, target, flag, true});
    return temporary;
}

void StagedFiles::write(const fs::path& temporary,
                        const std::function<void(const fs::path&)>& writer) const {
    const auto entry = std::find_if(entries_.begin(), entries_.end(),
                                    [&](const Entry& e) { return e.written == temporary; });
    if (entry == entries_.end()) {
        throw std::logic_error("StagedFiles::write: not a temporary of this set");
    }
    try {
        writer(temporary);
    } catch (const Error& e) {
        throw Error(entry->flag + ": cannot write " + quoted(entry->target) + ": " + e.what());
    }
}

void StagedFiles::adopt(const fs::path& written, const fs::path& target, const std::string& flag) {
    check(target, flag);
    entries_.push_back({written, target, flag, false});
}

void StagedFiles::commit() {
    for (const Entry& entry : entries_) {
        check(entry.target, entry.flag);
    }
    std::vector<Move> done;
    try {
        for (const Entry& entry : entries_) {
            if (replace_ == Replace::never) {
                if (!move_without_replacing(entry.written, entry.target, entry.flag)) {
                    throw Error(entry.flag + ": " + quoted(entry.target) +
                                " was created by another program while this one ran; not "
                                "replacing it (use --force to replace it)");
                }
                done.push_back({entry.target, {}});
                continue;
            }
            std::error_code error;
            Move move{entry.target, {}};
            if (fs::exists(fs::symlink_status(entry.target, error))) {
                move.backup = keep_previous(entry.target, entry.flag);
            }
            fs::rename(entry.written, entry.target, error);
            if (error) {
                if (!move.backup.empty()) {
                    move.undo();
                }
                throw Error(entry.flag + ": cannot write " + quoted(entry.target) + ": " +
                            error.message());
            }
            done.push_back(move);
        }
    } catch (...) {
        for (auto move = done.rbegin(); move != done.rend(); ++move) {
            move->undo();
        }
        throw;
    }
    committed_ = true;
    for (const Move& move : done) {
        std::error_code ignored;
        if (!move.backup.empty()) {
            fs::remove(move.backup, ignored);
        }
    }
}

}  // namespace parallax
