// Which GL_TIMER queries mean something (src/gpu/gl_context.hpp, timer_measures_draws): a
// software rasterizer's report about 0.01 ms for a draw of tens of milliseconds (llvmpipe, 2026:
// 0.011 ms against 26.7 ms of wall time), so bench and the viewer show wall time alone there.
#include <gtest/gtest.h>

#include "gpu/gl_context.hpp"
#include "support/run_cli.hpp"

namespace parallax {
namespace {

TEST(GpuTimer, SoftwareRasterizersTimeNothing) {
    EXPECT_FALSE(
        timer_measures_draws("llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6"));
    EXPECT_FALSE(timer_measures_draws("softpipe, 4.5 (Core Profile) Mesa 22.3.6"));
    EXPECT_FALSE(timer_measures_draws("Mesa swrast"));
    EXPECT_TRUE(timer_measures_draws("NVIDIA H100 80GB HBM3/PCIe/SSE2, 4.6.0 NVIDIA 550.54"));
    EXPECT_TRUE(timer_measures_draws("AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.6)"));
}

// bench on this machine's GPU: on a software rasterizer (llvmpipe on every machine the tests
// have run on) its header says the timer is left out and each row holds one number, the wall
// time; elsewhere each holds the timer and the wall time.
TEST(GpuTimer, BenchShowsTheTimerOnlyWhereItMeasures) {
    const testing::CliResult r = testing::run_cli(
        "bench --backend gpu --techniques none --sizes 32x18 --material-size 16 --frames 1");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::size_t header_end = r.out.find('\n');
    const std::string header = r.out.substr(0, header_end);
    const std::size_t row = r.out.find("\nnone");
    ASSERT_NE(row, std::string::npos) << r.out;
    const std::string line = r.out.substr(row + 1, r.out.find('\n', row + 1) - row - 1);
    if (header.find("llvmpipe") != std::string::npos) {
        EXPECT_NE(header.find("GPU timer measures nothing, so it is left out"), std::string::npos)
            << header;
        EXPECT_EQ(line.find(" / "), std::string::npos) << line;
    } else {
        EXPECT_NE(header.find("GPU timer / wall"), std::string::npos) << header;
        EXPECT_NE(line.find(" / "), std::string::npos) << line;
    }
}

}  // namespace
}  // namespace parallax
