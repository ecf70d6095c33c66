// A small tmpfs mounted on a fresh folder, to test full disks and read-only folders for real.
// Mounting needs root (CAP_SYS_ADMIN); where it fails, mounted() is false and the test skips.
#pragma once

#include <sys/mount.h>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"

namespace parallax::testing {

class TinyDisk {
  public:
    // `options` as for mount -o, e.g. "size=256k" or "ro,size=64k".
    explicit TinyDisk(const std::string& options) {
        mounted_ = ::mount("tmpfs", dir_.path().c_str(), "tmpfs", 0, options.c_str()) == 0;
        if (!mounted_ && options.rfind("ro,", 0) == 0) {
            // Some kernels refuse "ro" in the data string; the flag says the same.
            mounted_ = ::mount("tmpfs", dir_.path().c_str(), "tmpfs", MS_RDONLY,
                               options.substr(3).c_str()) == 0;
        }
    }
    ~TinyDisk() {
        if (mounted_) {
            ::umount2(dir_.path().c_str(), MNT_DETACH);
        }
    }
    TinyDisk(const TinyDisk&) = delete;
    TinyDisk& operator=(const TinyDisk&) = delete;

    bool mounted() const { return mounted_; }
    const std::filesystem::path& path() const { return dir_.path(); }
    std::filesystem::path operator/(const std::string& name) const { return dir_ / name; }

    // Fills the disk with a hidden file, then frees `pages` 4 KiB pages of it again: the space
    // left for what comes next.
    void fill_leaving(std::uintmax_t pages) {
        const std::filesystem::path filler = dir_ / ".filler";
        {
            std::FILE* file = std::fopen(filler.c_str(), "wb");
            const std::vector<char> block(4096, 'x');
            while (file != nullptr &&
                   std::fwrite(block.data(), 1, block.size(), file) == block.size() &&
                   std::fflush(file) == 0) {
            }
            if (file != nullptr) {
                std::fclose(file);
            }
        }
        const std::uintmax_t size = std::filesystem::file_size(filler) / 4096 * 4096;
        std::filesystem::resize_file(filler, size > pages * 4096 ? size - pages * 4096 : 0);
    }

  private:
    TempDir dir_;
    bool mounted_ = false;
};

}  // namespace parallax::testing
