#include "core/progress_line.hpp"

#include <algorithm>

#include <unistd.h>

namespace parallax {

ProgressLine::ProgressLine(std::string what, std::FILE* out)
    : what_(std::move(what)),
      out_(out),
      terminal_(out != nullptr && isatty(fileno(out))),
      start_(std::chrono::steady_clock::now()) {
    if (out_ != nullptr && !terminal_) {
        std::fprintf(out_, "%s ...\n", what_.c_str());
    }
}

void ProgressLine::update(double fraction) {
    const int percent = int(std::clamp(fraction, 0.0, 1.0) * 100.0);
    if (!terminal_ || percent == shown_percent_) {
        return;
    }
    shown_percent_ = percent;
    std::fprintf(out_, "\r%s: %3d%% (%.1f s)", what_.c_str(), percent, seconds());
    std::fflush(out_);
}

void ProgressLine::finish(const std::string& result) {
    if (out_ == nullptr) {
        return;
    }
    std::fprintf(out_, "%s%s: done in %.1f s%s%s\n", terminal_ ? "\r" : "", what_.c_str(),
                 seconds(), result.empty() ? "" : ", ", result.c_str());
}

double ProgressLine::seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace parallax
