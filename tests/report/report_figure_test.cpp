// The report's self-shadowing figure (docs/compare.md, "Bump mapping, X, X with self-shadowing";
// issue 13, item 5), from rows made here: no rendering, so the tiles, their order and their
// numbers are what report_html makes of the rows and nothing else.
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "eval/report.hpp"

namespace parallax {
namespace {

SweepRow row(const std::string& technique, const std::string& parameter, double coverage,
             double shadow) {
    SweepRow r;
    r.material = "cobbles";
    r.mesh = "sphere";
    r.elevation = 30.0f;
    r.technique = technique;
    r.parameter = parameter;
    r.backend = "cpu";
    r.metrics.coverage_mismatch = coverage;
    r.metrics.shadow_mismatch = shadow;
    const std::string name = technique + (parameter.empty() ? "" : "_" + parameter);
    r.image = std::regex_replace(name, std::regex("[ =]"), "") + ".png";
    r.truth_image = parameter.starts_with("shadows") ? "truth_shadows.png" : "truth.png";
    r.heatmap_image = "heat.png";
    return r;
}

// The captions of the figure whose heading has id `id`, in order.
std::vector<std::string> figure_captions(const std::string& html, const std::string& id) {
    const std::size_t start = html.find("<h2 id=\"" + id + "\"");
    EXPECT_NE(start, std::string::npos) << "no figure " << id;
    const std::size_t end = html.find("<h2 ", start + 1);
    const std::string figure = html.substr(start, end - start);
    static const std::regex caption("<figcaption>([^<]*)</figcaption>");
    std::vector<std::string> out;
    for (auto it = std::sregex_iterator(figure.begin(), figure.end(), caption);
         it != std::sregex_iterator(); ++it) {
        out.push_back((*it)[1].str());
    }
    return out;
}

SweepSpec spec() {
    SweepSpec s = quick_sweep();
    s.materials = {"cobbles"};
    s.meshes = {"sphere"};
    s.elevations = {30.0f};
    return s;
}

// bump / POM / POM with shadows / POM with silhouettes and shadows / VDM with shadows / truth.
TEST(ReportFigure, PomBesideItsSilhouettesAndVdmsShadows) {
    SweepResult result;
    result.rows = {row("bump", "", 0.0147, 0.0),
                   row("pom", "layers=8", 0.0147, 0.0),
                   row("pom", "layers=8 silhouettes=1", 0.0025, 0.0),
                   row("pom", "shadows", 0.0147, 0.0604),
                   row("pom", "shadows silhouettes=1", 0.0025, 0.0586),
                   row("vdm", "", 0.0052, 0.0),
                   row("vdm", "shadows", 0.0052, 0.1308)};
    const std::string html = report_html(spec(), result);
    EXPECT_NE(html.find("Bump mapping, pom, pom with silhouettes and self-shadowing</h2>"),
              std::string::npos);
    const std::vector<std::string> pom = figure_captions(html, "own-shadows-pom");
    const std::vector<std::string> expected = {
        "bump mapping",
        "pom &mdash; coverage mismatch 1.47 %",
        "pom with self-shadowing &mdash; shadow mismatch 6.04 %",
        "pom with silhouettes and self-shadowing &mdash; coverage mismatch 0.25 %, shadow "
        "mismatch 5.86 %",
        "vdm with self-shadowing &mdash; coverage mismatch 0.52 %, shadow mismatch 13.08 %",
        "truth with shadow rays"};
    EXPECT_EQ(pom, expected);
    // vdm's own figure has no second vdm tile and no curved shell.
    EXPECT_NE(html.find("Bump mapping, vdm, vdm with self-shadowing</h2>"), std::string::npos);
    EXPECT_EQ(figure_captions(html, "own-shadows-vdm").size(), 4u);
}

// A sweep without the curved shell or vdm names neither in the heading and draws neither tile.
TEST(ReportFigure, WithoutSilhouettesOrVdmTheFigureSaysSo) {
    SweepResult result;
    result.rows = {row("bump", "", 0.0147, 0.0), row("pom", "layers=8", 0.0147, 0.0),
                   row("pom", "shadows", 0.0147, 0.0604)};
    const std::string html = report_html(spec(), result);
    EXPECT_NE(html.find("Bump mapping, pom, pom with self-shadowing</h2>"), std::string::npos);
    EXPECT_EQ(html.find("vdm with"), std::string::npos);
    EXPECT_EQ(figure_captions(html, "own-shadows-pom").size(), 4u);
}

}  // namespace
}  // namespace parallax
