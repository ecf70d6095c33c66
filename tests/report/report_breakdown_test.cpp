// The report's recommendation and breakdowns (eval/report_breakdown.hpp) on rows whose answer
// is known: variant "a" is the most accurate looking down and poor at 5°, "b" the reverse,
// "c" nearly as good as "a" looking down at a third of its fetches; a shadow variant with the
// least error of all must not be picked (it moves no texel).
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "eval/report_breakdown.hpp"

namespace parallax {
namespace {

SweepRow row(const std::string& technique, const std::string& parameter, float elevation,
             const std::string& mesh, double uv, double fetches) {
    SweepRow r;
    r.material = "bricks";
    r.mesh = mesh;
    r.elevation = elevation;
    r.technique = technique;
    r.parameter = parameter;
    r.metrics.compared_pixels = 100;
    r.metrics.uv_mean = uv;
    r.metrics.mean_fetches = fetches;
    return r;
}

std::vector<SweepRow> known_rows() {
    std::vector<SweepRow> rows;
    for (const std::string mesh : {"plane", "sphere"}) {
        for (const float e : {90.0f, 60.0f, 5.0f}) {
            const bool down = e > 30.0f;
            rows.push_back(row("a", "", e, mesh, down ? 0.5 : 2.0, 10.0));
            rows.push_back(row("b", "", e, mesh, down ? 1.0 : 1.0, 4.0));
            rows.push_back(row("c", "", e, mesh, down ? 0.6 : 3.0, 3.0));
            rows.push_back(row("a", "shadows", e, mesh, 0.1, 12.0));
        }
    }
    return rows;
}

TEST(ReportRecommendation, PicksTheMostAccurateAndTheCheapAsGoodPerElevation) {
    const std::string html = recommendation_html(known_rows());
    // 90° and 60° share their picks: one sentence. c (0.6) is within 25 % of a (0.5).
    EXPECT_NE(html.find("<li>At 90&deg; and 60&deg;: <b>a</b> (0.500 texels mean uv error, 10.0 "
                        "fetches per pixel); as good within 25 % for fewer fetches: <b>c</b> "
                        "(0.600 texels, 3.0 fetches).</li>"),
              std::string::npos)
        << html;
    // At 5° b wins, and nothing cheaper is within 25 % of it.
    EXPECT_NE(html.find("<li>At 5&deg;: <b>b</b> (1.000 texels mean uv error, 4.0 fetches per "
                        "pixel).</li>"),
              std::string::npos)
        << html;
    EXPECT_EQ(html.find("shadows"), std::string::npos) << html;
    EXPECT_EQ(recommendation_html({}), "");
}

TEST(ReportBreakdown, OneColumnPerValueTheBestOfEachBold) {
    const std::string html = breakdown_html(known_rows());
    for (const std::string heading :
         {"<h3>By elevation</h3>", "<h3>By mesh</h3>", "<h3>By material</h3>"}) {
        EXPECT_NE(html.find(heading), std::string::npos) << heading;
    }
    EXPECT_NE(html.find("<th>90&deg;</th><th>60&deg;</th><th>5&deg;</th>"), std::string::npos)
        << html;
    // a's row: best looking down (bold), 2.000 at 5° (b's 1.000 is the bold one there).
    EXPECT_NE(html.find("<tr><td>a</td><td><b>0.500</b></td><td><b>0.500</b></td><td>2.000</td>"),
              std::string::npos)
        << html;
    EXPECT_NE(html.find("<td><b>1.000</b></td></tr>"), std::string::npos) << html;
    EXPECT_EQ(html.find("shadows"), std::string::npos) << html;
}

}  // namespace
}  // namespace parallax
