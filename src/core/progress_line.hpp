// A progress line for long work on stderr: rewritten in place on a terminal ("\r"), and in a
// log file only its first and last state, so logs stay readable.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace parallax {

class ProgressLine {
  public:
    // `what` names the work, e.g. "baking VDM table"; nothing is printed when `out` is null.
    ProgressLine(std::string what, std::FILE* out = stderr);
    // fraction in [0, 1]; redraws at most every 1%.
    void update(double fraction);
    // The final line with the elapsed time and `result` (e.g. "12.3 M rays/s").
    void finish(const std::string& result = "");
    double seconds() const;

  private:
    std::string what_;
    std::FILE* out_;
    bool terminal_;
    int shown_percent_ = -1;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace parallax
