// A set of output files that appears together or not at all: each file is first written to a
// hidden temporary on the file system of its target, and commit() moves them all into place,
// putting back every earlier file should one move fail. A failure before or during the commit
// therefore leaves the previous complete set (say a frame's PNG + EXR + JSON), never a mix of
// old and new files, and never a partial file.
//
// Targets are checked twice: when added (before the long work that produces them: the folder
// must exist and be writable, the target must not be a folder or an input, and, where
// replacing is refused, must not exist) and again at the commit, which also refuses, without
// a race, a target that another process created in between (docs/reliability.md).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/protected_inputs.hpp"

namespace parallax {

enum class Replace {
    existing,  // an existing target is replaced (it is the command's own earlier output)
    never,     // an existing target is an error: the command's --force was not given
};

class StagedFiles {
  public:
    explicit StagedFiles(Replace replace, ProtectedInputs inputs = {});
    // Removes the temporaries of a set that was not committed.
    ~StagedFiles();
    StagedFiles(const StagedFiles&) = delete;
    StagedFiles& operator=(const StagedFiles&) = delete;

    // Checks `target` (parallax::Error naming `flag` and the path), creates an empty hidden
    // temporary beside it, which proves its folder writable now, and returns the temporary's
    // path (it ends in the target's extension) for the caller to write the content into.
    std::filesystem::path add(const std::filesystem::path& target, const std::string& flag);

    // Calls `writer` with `temporary` (from add()); an Error it throws is passed on naming
    // the flag and the target rather than only the temporary.
    void write(const std::filesystem::path& temporary,
               const std::function<void(const std::filesystem::path&)>& writer) const;

    // Adds a file the caller has already written (on the target's file system, e.g. in a
    // staging folder) to be moved to `target` at the commit; checks `target` as add() does.
    void adopt(const std::filesystem::path& written, const std::filesystem::path& target,
               const std::string& flag);

    // Checks every target again, then moves every file into place, all or none.
    void commit();

  private:
    struct Entry {
        std::filesystem::path written;  // the temporary or adopted file
        std::filesystem::path target;
        std::string flag;
        bool temporary;  // created by add(), so removed by the destructor if not committed
    };
    void check(const std::filesystem::path& target, const std::string& flag) const;

    Replace replace_;
    ProtectedInputs inputs_;
    std::vector<Entry> entries_;
    bool committed_ = false;
};

}  // namespace parallax
