// A folder that a command writes many files into (gallery, compare) and that it shares with
// the user: other commands' output, the user's own files and folders (README: `compare
// --out-dir out`, then `gallery --out-dir out/torus`). The command only ever replaces or
// removes the files it wrote there itself, which it lists in a hidden manifest
// (".parallax-<command>-files.json"); a file of the same name that it did not write is an
// error, never replaced.
//
// The output is written into a hidden staging folder inside the target folder (so on its file
// system) and committed as one set (core/staged_files.hpp): a failure leaves the previous
// complete output. After the commit, files of the previous run that this run did not write
// again are removed, with folders they leave empty. docs/reliability.md.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/protected_inputs.hpp"

namespace parallax {

class OutputFolder {
  public:
    // Creates `folder` if missing (its parent must exist) and the staging folder in it, so a
    // path that is a file, a missing parent or an unwritable folder fails here, before any
    // work, with parallax::Error naming `flag` and the path. `command` names the manifest.
    OutputFolder(const std::filesystem::path& folder, const std::string& command,
                 const std::string& flag, ProtectedInputs inputs = {});
    // Removes the staging folder, and `folder` itself if it was created here and is empty.
    ~OutputFolder();
    OutputFolder(const OutputFolder&) = delete;
    OutputFolder& operator=(const OutputFolder&) = delete;

    // Where to write the output, under the names (relative paths) it will have in the folder.
    const std::filesystem::path& staging() const { return staging_; }

    // Calls `writer` with the staging path of `relative` (its folders created); an Error it
    // throws is passed on naming the flag and the file's name in the folder.
    void write(const std::filesystem::path& relative,
               const std::function<void(const std::filesystem::path&)>& writer) const;

    // Where there is no manifest: takes these relative paths, written by a version of the
    // command that kept none, as the command's own.
    void adopt_unlisted(const std::vector<std::filesystem::path>& relative);

    // Throws now when `relative` cannot be written: something there that the command did not
    // write, a folder, or an input. For names known before the long work.
    void check_free(const std::filesystem::path& relative) const;

    // Moves every file in the staging folder into the folder, all or none; then removes the
    // previous run's files that this run did not write, and records the new list.
    void commit();

  private:
    void write_manifest(const std::vector<std::filesystem::path>& files) const;

    std::filesystem::path folder_;
    std::string command_;
    std::string flag_;
    ProtectedInputs inputs_;
    bool created_ = false;
    bool has_manifest_ = false;
    std::vector<std::filesystem::path> owned_;  // relative, from the manifest
    std::filesystem::path staging_;
};

}  // namespace parallax
