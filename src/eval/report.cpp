#include "eval/report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/html.hpp"
#include "eval/heatmap.hpp"
#include "eval/report_breakdown.hpp"

namespace parallax {
namespace {

void write_text(const std::filesystem::path& path, const std::string& text) {
    write_file_atomically(path, [&](const std::filesystem::path& temporary) {
        std::ofstream out(temporary, std::ios::binary);
        out << text;
        out.close();
        if (!out) {
            throw Error("cannot write '" + path.string() + "'");
        }
    });
}

// RFC 4180: a field with a comma, quote or line break is quoted, its quotes doubled.
std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos) {
        return text;
    }
    std::string out = "\"";
    for (const char c : text) {
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    return out + "\"";
}

std::string hex(glm::vec3 c) {
    return fmt::format("#{:02x}{:02x}{:02x}", int(std::lround(c.r * 255.0f)),
                       int(std::lround(c.g * 255.0f)), int(std::lround(c.b * 255.0f)));
}

// The sweep's materials by name, comma-separated: the built-ins, then the files' stems.
std::string material_names(const SweepSpec& spec) {
    std::string names;
    for (const SweepMaterial& m : sweep_materials(spec)) {
        names += (names.empty() ? "" : ", ") + m.name;
    }
    return names;
}

nlohmann::json metrics_json(const FrameMetrics& m) {
    return {{"compared_pixels", m.compared_pixels},
            {"uv_mean", m.uv_mean},
            {"uv_p95", m.uv_p95},
            {"uv_p99", m.uv_p99},
            {"uv_max", m.uv_max},
            {"uv_over_1_texel", m.uv_over_1_texel},
            {"coverage_mismatch", m.coverage_mismatch},
            {"color_rmse", m.color_rmse},
            {"color_psnr", m.color_psnr},
            {"color_ssim", m.color_ssim},
            {"shadow_mismatch", m.shadow_mismatch},
            {"part_mismatch", m.part_mismatch},
            {"mean_fetches", m.mean_fetches},
            {"max_fetches", m.max_fetches},
            {"wall_seconds", m.wall_seconds}};
}

std::string view_name(const SweepRow& r) {
    return fmt::format("{} on {}, {:g}\u00b0 elevation", r.material, r.mesh, r.elevation);
}

// ---- the cost/quality plot -------------------------------------------------------------------

struct PlotBox {
    double x0, y0, x1, y1;
    bool overlaps(const PlotBox& o) const {
        return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
    }
};

// A step of 1, 2 or 5 times a power of ten giving about `ticks` intervals up to `max`.
double nice_step(double max, int ticks) {
    const double raw = max / ticks;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    for (const double m : {1.0, 2.0, 5.0}) {
        if (m * power >= raw) {
            return m * power;
        }
    }
    return 10.0 * power;
}

// Mean uv error (log y) against mean fetches per pixel (x), one marker and label per variant,
// the Pareto frontier joined by a line. Labels that would overlap a placed one move down
// (or up) in steps with a leader line, so every label stays legible.
std::string frontier_svg(const std::vector<VariantSummary>& summary) {
    constexpr double W = 980, H = 520, left = 70, right = 200, top = 20, bottom = 56;
    constexpr double kFloor = 1e-3;  // a perfect variant (0 texels) is drawn on this line
    const double plot_w = W - left - right, plot_h = H - top - bottom;
    double max_fetches = 1.0, lo = 1e9, hi = -1e9;
    for (const VariantSummary& v : summary) {
        max_fetches = std::max(max_fetches, v.mean_fetches);
        const double y = std::log10(std::max(v.uv_mean, kFloor));
        lo = std::min(lo, y);
        hi = std::max(hi, y);
    }
    const double step = nice_step(max_fetches * 1.05, 6);
    const double x_max = std::ceil(max_fetches * 1.05 / step) * step;
    const double y_lo = std::floor(lo), y_hi = std::max(std::ceil(hi), y_lo + 1.0);
    const auto px = [&](double fetches) { return left + fetches / x_max * plot_w; };
    const auto py = [&](double uv) {
        return top + (y_hi - std::log10(std::max(uv, kFloor))) / (y_hi - y_lo) * plot_h;
    };

    std::ostringstream s;
    s << fmt::format(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"{0}\" height=\"{1}\" "
        "viewBox=\"0 0 {0} {1}\" role=\"img\" aria-label=\"mean uv error against mean fetches "
        "per pixel\">\n",
        W, H);
    s << fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" class=\"frame\"/>\n", left,
                     top, plot_w, plot_h);
    // Decades, and 2 and 5 within each when the plot spans few decades (so values can be read).
    const bool minor = y_hi - y_lo <= 2.0;
    for (double e = y_lo; e <= y_hi + 1e-9; e += 1.0) {
        for (const double m : {1.0, 2.0, 5.0}) {
            const double value = m * std::pow(10.0, e);
            if ((m != 1.0 && !minor) || std::log10(value) > y_hi + 1e-9) {
                continue;
            }
            const double y = py(value);
            s << fmt::format(
                "<line x1=\"{}\" x2=\"{}\" y1=\"{:.1f}\" y2=\"{:.1f}\" class=\"grid\"/><text "
                "x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\">{:g}</text>\n",
                left, left + plot_w, y, y, left - 6, y + 4, value);
        }
    }
    for (double f = 0.0; f <= x_max + 1e-9; f += step) {
        const double x = px(f);
        s << fmt::format(
            "<line x1=\"{:.1f}\" x2=\"{:.1f}\" y1=\"{}\" y2=\"{}\" class=\"grid\"/><text "
            "x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{:g}</text>\n",
            x, x, top, top + plot_h, x, top + plot_h + 16, f);
    }
    s << fmt::format(
        "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">mean technique fetches per pixel</text>\n"
        "<text transform=\"translate(16 {}) rotate(-90)\" text-anchor=\"middle\">mean uv error, "
        "texels (log)</text>\n",
        left + plot_w / 2, H - 14, top + plot_h / 2);

    std::vector<const VariantSummary*> frontier;
    for (const VariantSummary& v : summary) {
        if (v.pareto) {
            frontier.push_back(&v);
        }
    }
    std::sort(frontier.begin(), frontier.end(),
              [](auto* a, auto* b) { return a->mean_fetches < b->mean_fetches; });
    s << "<polyline class=\"frontier\" points=\"";
    for (const VariantSummary* v : frontier) {
        s << fmt::format("{:.1f},{:.1f} ", px(v->mean_fetches), py(v->uv_mean));
    }
    s << "\"/>\n";

    // Labels of variants at the same spot (e.g. none and bump) are joined into one.
    std::vector<std::pair<glm::dvec2, std::string>> labels;
    for (const VariantSummary& v : summary) {
        const glm::dvec2 p(px(v.mean_fetches), py(v.uv_mean));
        s << fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4.5\" class=\"{}\"/>\n", p.x, p.y,
                         v.pareto ? "on-frontier" : "dominated");
        const std::string name = variant_name(v.technique, v.parameter);
        const auto same = std::find_if(labels.begin(), labels.end(), [&](const auto& l) {
            return glm::distance(l.first, p) < 3.0;
        });
        if (same != labels.end()) {
            same->second += ", " + name;
        } else {
            labels.emplace_back(p, name);
        }
    }
    std::vector<PlotBox> placed;
    for (const auto& [p, text] : labels) {
        const double w = 6.2 * double(text.size()), h = 13.0;
        for (int attempt = 0;; ++attempt) {
            const int k = (attempt + 1) / 2 * (attempt % 2 ? 1 : -1);  // 0, +1, -1, +2, -2, ...
            const PlotBox box{p.x + 7, p.y - 10 + k * h, p.x + 7 + w, p.y - 10 + k * h + h};
            const bool free = std::none_of(placed.begin(), placed.end(),
                                           [&](const PlotBox& b) { return b.overlaps(box); });
            if (free || attempt > 40) {
                if (k != 0) {
                    s << fmt::format(
                        "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" "
                        "class=\"leader\"/>\n",
                        p.x, p.y, box.x0, box.y1 - 4);
                }
                s << fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" class=\"label\">{}</text>\n",
                                 box.x0, box.y1 - 3, html_escape(text));
                placed.push_back(box);
                break;
            }
        }
    }
    s << "</svg>\n";
    return s.str();
}

// ---- page sections ---------------------------------------------------------------------------

std::string summary_table(const std::vector<VariantSummary>& summary, Backend backend) {
    std::ostringstream h;
    h << "<table class=\"summary\">\n<thead><tr><th>#</th><th>technique</th><th>parameter</th>"
      << "<th>mean uv error<br>(texels)</th><th>p95 uv error<br>(texels)</th>"
      << "<th>&gt; 1 texel</th><th>coverage<br>mismatch</th><th>PSNR<br>(dB)</th>"
      << "<th>SSIM</th><th>fetches<br>per pixel</th><th>ms per<br>frame (" << backend_name(backend)
      << ")</th><th>baked data<br>(MB on the GPU)</th><th>bake<br>(s, once)</th><th>views</th>"
      << "<th>on the<br>frontier</th></tr></thead>\n<tbody>\n";
    int rank = 0;
    for (const VariantSummary& v : summary) {
        h << fmt::format(
            "<tr><td>{}</td><td><b>{}</b></td><td>{}</td><td><span class=\"swatch\" "
            "style=\"background:{}\"></span>{:.3f}</td><td>{:.3f}</td><td>{:.1f} %</td>"
            "<td>{:.2f} %</td><td>{:.2f}</td><td>{:.4f}</td><td>{:.1f}</td><td>{:.2f}</td>"
            "<td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            ++rank, html_escape(v.technique), html_escape(v.parameter), hex(heat_color(v.uv_mean)),
            v.uv_mean, v.uv_p95, 100.0 * v.uv_over_1_texel, 100.0 * v.coverage_mismatch,
            v.color_psnr, v.color_ssim, v.mean_fetches, v.ms,
            v.baked_mb > 0.0 ? fmt::format("{:.2f}", v.baked_mb) : "&ndash;",
            v.baked_mb == 0.0      ? "&ndash;"
            : v.bake_seconds < 0.0 ? "unknown"
                                   : fmt::format("{:.2f}", v.bake_seconds),
            v.views, v.pareto ? "&#10003;" : "");
    }
    h << "</tbody></table>\n";
    return h.str();
}

// Shimmer per animated variant: the truth (its own frame change) first, then the variants
// closest to its change first.
std::string shimmer_table(const SweepSpec& spec, const SweepResult& result) {
    std::vector<const SweepAnimation*> order;
    for (const SweepAnimation& a : result.animations) {
        order.push_back(&a);
    }
    std::stable_sort(order.begin(), order.end(), [](const auto* a, const auto* b) {
        return (a->technique == "truth") > (b->technique == "truth") ||
               ((a->technique == "truth") == (b->technique == "truth") &&
                std::fabs(a->shimmer) < std::fabs(b->shimmer));
    });
    std::ostringstream h;
    h << fmt::format(
        "<p>Shimmer: the animation's mean frame-to-frame colour change minus the truth "
        "animation's ({}&times;{} rays per pixel), over every pixel and channel of the "
        "display-encoded frames (1 = full scale; &times;255 for 8-bit steps). Positive: the "
        "technique flickers or crawls more than the truth; negative: it changes less (blur, or "
        "motion it misses). docs/metrics.md defines it.</p>\n",
        spec.truth_spp, spec.truth_spp);
    h << "<table class=\"summary\">\n<thead><tr><th>technique</th><th>parameter</th>"
      << "<th>mean frame<br>change</th><th>shimmer</th></tr></thead>\n<tbody>\n";
    for (const SweepAnimation* a : order) {
        h << fmt::format(
            "<tr><td><b>{}</b></td><td>{}</td><td>{:.4f}</td><td>{}</td></tr>\n",
            html_escape(a->technique), html_escape(a->parameter), a->mean_frame_change,
            a->technique == "truth" ? std::string("&mdash;") : fmt::format("{:+.4f}", a->shimmer));
    }
    h << "</tbody></table>\n";
    return h.str();
}

std::string animations_section(const SweepSpec& spec, const SweepResult& result) {
    std::ostringstream h;
    if (result.animations.empty()) {
        h << "<p>None: the sweep ran with <code>--animation-frames 0</code>.</p>\n";
        return h.str();
    }
    h << "<p>" << html_escape(result.showcase) << ", the camera's yaw swinging &plusmn;30&deg; "
      << "about " << spec.yaw << "&deg; over " << spec.animation_frames << " frames; each "
      << "technique at its largest parameter value in the sweep. Where the texture slides over "
      << "the surface as the camera moves, the technique misjudges depth.</p>\n"
      << shimmer_table(spec, result) << "<div class=\"anims\">\n";
    for (const SweepAnimation& a : result.animations) {
        const std::string name = variant_name(a.technique, a.parameter);
        h << fmt::format(
            "<figure><img src=\"anim/{}\" tabindex=\"0\" width=\"{}\" height=\"{}\" "
            "alt=\"{}\"><figcaption>{}"
            "{}</figcaption></figure>\n",
            html_escape(a.file), spec.animation_width, spec.animation_height, html_escape(name),
            html_escape(name),
            a.technique == "truth"
                ? fmt::format(" &mdash; frame change {:.4f}", a.mean_frame_change)
                : fmt::format(" &mdash; shimmer {:+.4f}", a.shimmer));
    }
    h << "</div>\n";
    return h.str();
}

std::string views_section(const SweepSpec& spec, const std::vector<SweepRow>& rows) {
    std::ostringstream h;
    const std::string size = fmt::format("width=\"{}\" height=\"{}\"", spec.width, spec.height);
    for (std::size_t i = 0; i < rows.size();) {
        const SweepRow& first = rows[i];
        h << "<section class=\"view\"><h3>" << html_escape(view_name(first)) << "</h3>\n"
          << "<div class=\"tiles\">\n"
          << fmt::format(
                 "<figure class=\"pair truth\"><div><img src=\"images/{}\" {} loading=\"lazy\" "
                 "tabindex=\"0\" alt=\"truth\"><p>The ray-traced displaced surface: every frame of "
                 "this view "
                 "is measured against it.</p></div><figcaption><b>truth</b></figcaption>"
                 "</figure>\n",
                 html_escape(first.truth_image), size);
        for (; i < rows.size() && view_name(rows[i]) == view_name(first); ++i) {
            const SweepRow& r = rows[i];
            const std::string name = html_escape(variant_name(r.technique, r.parameter));
            h << fmt::format(
                "<figure class=\"pair\"><div><img src=\"images/{}\" {} loading=\"lazy\" "
                "tabindex=\"0\" alt=\"{}\"><img src=\"images/{}\" {} loading=\"lazy\" "
                "tabindex=\"0\" alt=\"{} uv error\"></div>"
                "<figcaption><b>{}</b> &mdash; uv error {:.3f} mean, {:.2f} p95, {:.1f} % &gt; 1 "
                "texel; coverage mismatch {:.2f} %; PSNR {:.1f} dB; {:.1f} fetches/px"
                "</figcaption></figure>\n",
                html_escape(r.image), size, name, html_escape(r.heatmap_image), size, name, name,
                r.metrics.uv_mean, r.metrics.uv_p95, 100.0 * r.metrics.uv_over_1_texel,
                100.0 * r.metrics.coverage_mismatch, r.metrics.color_psnr, r.metrics.mean_fetches);
        }
        h << "</div></section>\n";
    }
    return h.str();
}

// The lecture notes' figure (Wang et al. 2003, figure 1), for every technique with its own
// shadow method in shared code (vdm: its table test): bump mapping, the technique, the technique
// with its self-shadowing, and the truth with shadow rays, side by side for every material and
// mesh at the elevation nearest 30°. Empty when the sweep has none of them.
std::string own_shadows_section(const SweepSpec& spec, const std::vector<SweepRow>& rows) {
    const auto find = [&](const SweepRow& view, const std::string& technique,
                          const std::string& parameter) {
        const auto it = std::find_if(rows.begin(), rows.end(), [&](const SweepRow& r) {
            return view_name(r) == view_name(view) && r.technique == technique &&
                   r.parameter == parameter;
        });
        return it == rows.end() ? nullptr : &*it;
    };
    float elevation = spec.elevations.front();
    for (const float e : spec.elevations) {
        elevation = std::fabs(e - 30.0f) < std::fabs(elevation - 30.0f) ? e : elevation;
    }
    std::string sections;
    for (const TechniqueInfo& t : all_techniques()) {
        if (t.shadow == nullptr) {
            continue;
        }
        std::ostringstream h;
        const std::string size = fmt::format("width=\"{}\" height=\"{}\"", spec.width, spec.height);
        // Per view, the technique's first variant without its shadows (vdm's only one; pom's
        // first layer count) beside the shadows variant, the one with silhouettes as well where
        // the sweep has it, and vdm's shadows (issue 13's bump / POM / POM with silhouettes and
        // shadows / VDM with shadows / truth).
        std::set<std::string> shown;
        bool any_outlined = false;
        bool any_vdm = false;
        for (const SweepRow& r : rows) {
            if (r.technique != t.name || r.parameter.starts_with("shadows") ||
                r.elevation != elevation || !shown.insert(view_name(r)).second) {
                continue;
            }
            const SweepRow* shadowed = find(r, t.name, shadows_parameter());
            const SweepRow* outlined =
                find(r, t.name, shadows_parameter(&parameter_axis("silhouettes")));
            const SweepRow* bump = find(r, "bump", "");
            const std::string vdm = technique_info(Technique::vdm).name;
            const SweepRow* vdm_shadowed =
                t.name == vdm ? nullptr : find(r, vdm, shadows_parameter());
            any_outlined = any_outlined || (shadowed && outlined);
            any_vdm = any_vdm || (shadowed && vdm_shadowed);
            h << "<section class=\"view\"><h3>" << html_escape(view_name(r)) << "</h3>\n"
              << "<div class=\"anims\">\n";
            const auto tile = [&](const std::string& image, const std::string& caption) {
                h << fmt::format(
                    "<figure><img src=\"images/{}\" {} loading=\"lazy\" tabindex=\"0\" alt=\"{}\">"
                    "<figcaption>{}</figcaption></figure>\n",
                    html_escape(image), size, html_escape(caption), caption);
            };
            if (bump) {
                tile(bump->image, "bump mapping");
            }
            tile(r.image, fmt::format("{} &mdash; coverage mismatch {:.2f} %", t.name,
                                      100.0 * r.metrics.coverage_mismatch));
            if (shadowed) {
                tile(shadowed->image,
                     fmt::format("{} with self-shadowing &mdash; shadow mismatch {:.2f} %", t.name,
                                 100.0 * shadowed->metrics.shadow_mismatch));
                if (outlined) {
                    tile(outlined->image,
                         fmt::format("{} with silhouettes and self-shadowing &mdash; coverage "
                                     "mismatch {:.2f} %, shadow mismatch {:.2f} %",
                                     t.name, 100.0 * outlined->metrics.coverage_mismatch,
                                     100.0 * outlined->metrics.shadow_mismatch));
                }
                if (vdm_shadowed) {
                    tile(vdm_shadowed->image,
                         fmt::format("{} with self-shadowing &mdash; coverage mismatch {:.2f} %, "
                                     "shadow mismatch {:.2f} %",
                                     vdm, 100.0 * vdm_shadowed->metrics.coverage_mismatch,
                                     100.0 * vdm_shadowed->metrics.shadow_mismatch));
                }
                tile(shadowed->truth_image, "truth with shadow rays");
            } else {
                tile(r.truth_image, "truth");
            }
            h << "</div></section>\n";
        }
        if (h.tellp() == 0) {
            continue;
        }
        sections += fmt::format(
            "<h2 id=\"own-shadows-{0}\">Bump mapping, {0}, {0} with {3}self-shadowing</h2>\n"
            "<p>As in the notes' figure (Wang et al. 2003, figure 1): the silhouette and the "
            "self-shadows come from {0}'s own data ({1}: {2}) alone{4}{5}.</p>\n",
            t.name, t.paper, t.data, any_outlined ? "silhouettes and " : "",
            any_outlined ? ", the silhouette from the curved shell (docs/techniques/silhouettes.md)"
                         : "",
            any_vdm ? "; vdm with its table's shadows beside it" : "");
        sections += h.str();
    }
    return sections;
}

// The navigation links to own_shadows_section's figures.
std::string own_shadows_links(const std::vector<SweepRow>& rows) {
    std::string links;
    for (const TechniqueInfo& t : all_techniques()) {
        if (t.shadow != nullptr && std::any_of(rows.begin(), rows.end(), [&](const SweepRow& r) {
                return r.technique == t.name && !r.parameter.starts_with("shadows");
            })) {
            links += fmt::format("<a href=\"#own-shadows-{0}\">{0} figure</a>", t.name);
        }
    }
    return links;
}

constexpr const char* kStyle = R"(
body{font-family:system-ui,sans-serif;background:#16181d;color:#e6e6e6;margin:2em;max-width:1800px}
a{color:#8cf}
nav a{margin-right:1.2em}
table.summary{border-collapse:collapse;font-size:.92em}
.summary th,.summary td{padding:.3em .7em;border-bottom:1px solid #333;text-align:right}
.summary th{background:#21242b;vertical-align:bottom}
.summary td:nth-child(2),.summary td:nth-child(3){text-align:left;white-space:nowrap}
.swatch{display:inline-block;width:.8em;height:.8em;margin-right:.4em;border-radius:2px}
svg{font-size:12px;fill:#e6e6e6;color:#e6e6e6}
svg .frame{fill:#1c1f25;stroke:#555}
svg .grid{stroke:#333}
svg .frontier{fill:none;stroke:#f98c0a;stroke-width:2}
svg .on-frontier{fill:#f98c0a;stroke:#fff}
svg .dominated{fill:none;stroke:#9ab;stroke-width:1.5}
svg .leader{stroke:#777}
svg .label{font-size:11px}
.anims,.tiles{display:grid;gap:1em;grid-template-columns:repeat(auto-fill,minmax(260px,1fr))}
.tiles{grid-template-columns:repeat(auto-fill,minmax(560px,1fr))}
figure{margin:0;background:#21242b;padding:.5em;border-radius:6px}
figure img{width:100%;height:auto;display:block}
.pair div{display:grid;grid-template-columns:1fr 1fr;gap:.3em}
figure.truth{outline:2px solid #f98c0a}
figure.truth p{margin:0;align-self:center;font-size:.85em;color:#9ab}
figcaption{font-size:.85em;margin-top:.4em}
.view h3{margin:1.6em 0 .5em}
.recommendation li{margin:.3em 0}
img[tabindex]{cursor:zoom-in}
img[tabindex]:focus{position:fixed;inset:0;margin:auto;width:min(96vw,calc(92vh*16/9));
height:auto;z-index:10;cursor:zoom-out;image-rendering:pixelated;outline:4px solid #f98c0a;
box-shadow:0 0 0 100vmax rgba(0,0,0,.8)}
)";

// Which level the searches fetch heights at (docs/conventions.md, "Level of detail").
std::string height_lod_paragraph(const SweepSpec& spec) {
    std::vector<std::string> names;
    for (const HeightLod h : spec.height_lods) {
        names.push_back(height_lod_info(h).name);
    }
    std::vector<std::string> searches;  // the registry's techniques with height fetches
    for (const TechniqueInfo& t : all_techniques()) {
        if (t.height_search != HeightSearch::none) {
            searches.push_back(t.name);
        }
    }
    if (names.empty()) {
        return "";  // no technique of the sweep fetches heights
    }
    return fmt::format(
        "<p>Height level of detail (the level of every height fetch of {}; shading keeps the "
        "footprint's): <b>{}</b>{}.</p>\n",
        html_escape(fmt::format("{}", fmt::join(searches, ", "))),
        html_escape(fmt::format("{}", fmt::join(names, ", "))),
        spec.height_lods != std::vector<HeightLod>{kDefaultHeightLod}
            ? ", each variant once per policy, named by <code>lod=</code> in its parameter"
            : "");
}

}  // namespace

std::vector<VariantSummary> summarize(const std::vector<SweepRow>& rows) {
    std::vector<VariantSummary> summary;
    std::vector<int> uv_views;  // views with compared pixels, per variant
    for (const SweepRow& r : rows) {
        auto it = std::find_if(summary.begin(), summary.end(), [&](const VariantSummary& v) {
            return v.technique == r.technique && v.parameter == r.parameter;
        });
        if (it == summary.end()) {
            summary.push_back({r.technique, r.parameter});
            uv_views.push_back(0);
            it = summary.end() - 1;
        }
        const FrameMetrics& m = r.metrics;
        it->views += 1;
        if (m.compared_pixels > 0) {
            uv_views[std::size_t(it - summary.begin())] += 1;
            it->uv_mean += m.uv_mean;
            it->uv_p95 += m.uv_p95;
            it->uv_over_1_texel += m.uv_over_1_texel;
        }
        it->coverage_mismatch += m.coverage_mismatch;
        it->color_psnr += m.color_psnr;
        it->color_ssim += m.color_ssim;
        it->mean_fetches += m.mean_fetches;
        it->ms += 1000.0 * m.wall_seconds;
        it->baked_mb += double(r.baked_bytes) / 1e6;
        it->bake_seconds = add_bake_seconds(it->bake_seconds, r.bake_seconds);
    }
    for (std::size_t i = 0; i < summary.size(); ++i) {
        VariantSummary& v = summary[i];
        const double uv_n = std::max(uv_views[i], 1);
        v.uv_mean /= uv_n;
        v.uv_p95 /= uv_n;
        v.uv_over_1_texel /= uv_n;
        v.coverage_mismatch /= v.views;
        v.color_psnr /= v.views;
        v.color_ssim /= v.views;
        v.mean_fetches /= v.views;
        v.ms /= v.views;
        v.baked_mb /= v.views;
        v.bake_seconds = v.bake_seconds < 0.0 ? -1.0 : v.bake_seconds / v.views;
    }
    for (VariantSummary& v : summary) {
        v.pareto = std::none_of(summary.begin(), summary.end(), [&](const VariantSummary& o) {
            return o.mean_fetches <= v.mean_fetches && o.uv_mean <= v.uv_mean &&
                   (o.mean_fetches < v.mean_fetches || o.uv_mean < v.uv_mean);
        });
    }
    std::stable_sort(
        summary.begin(), summary.end(),
        [](const VariantSummary& a, const VariantSummary& b) { return a.uv_mean < b.uv_mean; });
    return summary;
}

std::string results_csv(const std::vector<SweepRow>& rows) {
    // fmt's "{}" prints the shortest text that reads back as the same double.
    std::string csv =
        "material,mesh,elevation,technique,parameter,height_lod,compared_pixels,uv_mean,uv_p95,"
        "uv_p99,"
        "uv_max,uv_over_1_texel,coverage_mismatch,color_rmse,color_psnr,color_ssim,"
        "shadow_mismatch,part_mismatch,mean_fetches,max_fetches,backend,wall_seconds,image,truth_"
        "image,"
        "heatmap_image,truth_spp,baked_bytes,bake_seconds\n";
    for (const SweepRow& r : rows) {
        const FrameMetrics& m = r.metrics;
        csv += fmt::format(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
            csv_field(r.material), csv_field(r.mesh), r.elevation, csv_field(r.technique),
            csv_field(r.parameter), csv_field(r.height_lod), m.compared_pixels, m.uv_mean, m.uv_p95,
            m.uv_p99, m.uv_max, m.uv_over_1_texel, m.coverage_mismatch, m.color_rmse, m.color_psnr,
            m.color_ssim, m.shadow_mismatch, m.part_mismatch, m.mean_fetches, m.max_fetches,
            csv_field(r.backend), m.wall_seconds, csv_field("report/images/" + r.image),
            csv_field("report/images/" + r.truth_image),
            csv_field("report/images/" + r.heatmap_image), r.truth_spp, r.baked_bytes,
            r.bake_seconds);
    }
    return csv;
}

std::string animations_csv(const SweepSpec& spec, const SweepResult& result) {
    std::string csv =
        "technique,parameter,backend,frames,truth_spp,mean_frame_change,shimmer,file\n";
    for (const SweepAnimation& a : result.animations) {
        csv += fmt::format(
            "{},{},{},{},{},{},{},{}\n", csv_field(a.technique), csv_field(a.parameter),
            a.technique == "truth" ? "cpu" : backend_name(spec.backend), spec.animation_frames,
            spec.truth_spp, a.mean_frame_change, a.shimmer, csv_field("report/anim/" + a.file));
    }
    return csv;
}

nlohmann::json results_json(const SweepSpec& spec, const SweepResult& result) {
    nlohmann::json rows = nlohmann::json::array();
    for (const SweepRow& r : result.rows) {
        rows.push_back({{"material", r.material},
                        {"mesh", r.mesh},
                        {"elevation", r.elevation},
                        {"technique", r.technique},
                        {"parameter", r.parameter},
                        {"height_lod", r.height_lod},
                        {"backend", r.backend},
                        {"truth_spp", r.truth_spp},
                        {"baked_bytes", r.baked_bytes},
                        {"bake_seconds", r.bake_seconds},
                        {"metrics", metrics_json(r.metrics)},
                        {"images",
                         {{"technique", "report/images/" + r.image},
                          {"truth", "report/images/" + r.truth_image},
                          {"heatmap", "report/images/" + r.heatmap_image}}}});
    }
    nlohmann::json summary = nlohmann::json::array();
    for (const VariantSummary& v : summarize(result.rows)) {
        summary.push_back({{"technique", v.technique},
                           {"parameter", v.parameter},
                           {"backend", backend_name(spec.backend)},
                           {"views", v.views},
                           {"uv_mean", v.uv_mean},
                           {"uv_p95", v.uv_p95},
                           {"uv_over_1_texel", v.uv_over_1_texel},
                           {"coverage_mismatch", v.coverage_mismatch},
                           {"color_psnr", v.color_psnr},
                           {"color_ssim", v.color_ssim},
                           {"mean_fetches", v.mean_fetches},
                           {"ms", v.ms},
                           {"baked_mb", v.baked_mb},
                           {"bake_seconds", v.bake_seconds},
                           {"pareto", v.pareto}});
    }
    nlohmann::json animations = nlohmann::json::array();
    for (const SweepAnimation& a : result.animations) {
        animations.push_back({{"technique", a.technique},
                              {"parameter", a.parameter},
                              {"file", "report/anim/" + a.file},
                              {"frames", spec.animation_frames},
                              {"truth_spp", spec.truth_spp},
                              {"mean_frame_change", a.mean_frame_change},
                              {"shimmer", a.shimmer}});
    }
    return {{"generator", kCompareGenerator},
            {"version", PARALLAX_VERSION},
            {"spec", sweep_to_json(spec)},
            {"renderer", result.renderer},
            {"showcase", result.showcase},
            {"truth_build_seconds", result.truth_build_seconds},
            {"total_seconds", result.total_seconds},
            {"summary", summary},
            {"rows", rows},
            {"animations", animations}};
}

std::string report_html(const SweepSpec& spec, const SweepResult& result) {
    const std::vector<VariantSummary> summary = summarize(result.rows);
    std::ostringstream h;
    h << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      << "<title>parallax compare</title>\n<style>" << kStyle << "</style></head><body>\n"
      << "<h1>parallax compare</h1>\n"
      << fmt::format(
             "<p>{} technique frames: {} technique variants on {} views (materials {}; meshes "
             "{}; elevations {}&deg;), each compared with the ray-traced truth of the same view. "
             "{}&times;{} pixels, yaw {:g}&deg;, distance {:g}, depth scale {:g} uv, built-in "
             "materials at {}&sup2; texels. The sweep took {:.1f} s, of which {:.1f} s building "
             "the truth micro-meshes.</p>\n",
             result.rows.size(), summary.size(),
             result.rows.size() / std::max<std::size_t>(summary.size(), 1),
             html_escape(material_names(spec)),
             html_escape(fmt::format("{}", fmt::join(spec.meshes, ", "))),
             fmt::format("{:g}", fmt::join(spec.elevations, ", ")), spec.width, spec.height,
             spec.yaw, spec.distance, spec.depth_scale, spec.material_size, result.total_seconds,
             result.truth_build_seconds)
      << height_lod_paragraph(spec)
      << "<p>Data: <a href=\"../results.csv\">results.csv</a> (one row per frame), "
      << "<a href=\"../results.json\">results.json</a> (the sweep, the rows and this summary), "
      << "<a href=\"../animations.csv\">animations.csv</a> (shimmer per animation). "
      << "What the numbers mean: docs/metrics.md; how to read this page: docs/compare.md.</p>\n"
      << "<nav><a href=\"#recommendation\">which technique, where</a><a href=\"#summary\">"
      << "summary</a><a href=\"#breakdown\">by elevation, mesh, material</a>"
      << "<a href=\"#frontier\">cost and quality</a>" << own_shadows_links(result.rows)
      << "<a href=\"#animations\">animations</a><a href=\"#views\">every view</a></nav>\n"
      << "<h2 id=\"recommendation\">Which technique, where</h2>\n<p>From this sweep's numbers "
      << "alone, per camera elevation: the variant with the least mean uv error there, and the "
      << "cheapest one whose error is within "
      << fmt::format("{:.0f}", 100.0 * (kAsGoodFactor - 1.0))
      << " % of it (shadow variants left out: they move no texel). Other materials, meshes and "
      << "image sizes may choose otherwise: run compare on yours.</p>\n"
      << recommendation_html(result.rows)
      << "<h2 id=\"summary\">Summary, best first</h2>\n<p>Each number is the mean over the "
      << "views of the per-frame value (uv error over the pixels both frames cover). "
      << fmt::format(
             "Technique frames rendered by <b>{}</b>{}; the truth is ray traced on the "
             "CPU. PSNR and SSIM compare with the truth's colour from <b>{}&times;{} rays per "
             "pixel</b> (--truth-spp {}), uv and coverage with its pixel-centre ray.</p>\n",
             html_escape(result.renderer),
             spec.backend == Backend::gpu ? " (ms per frame: the draw, uploads and the read-back)"
                                          : "",
             spec.truth_spp, spec.truth_spp, spec.truth_spp)
      << "<p>Baked data: the bytes of the textures the variant reads beyond the material "
      << "itself (which every technique reads: RGBA32F, 5.6 MB at 512&sup2; with its mips), as "
      << "the GPU holds them; bake: the wall time of its bakes on the machine that baked them "
      << "(the cache keeps it; unknown for a table file given), once per material.</p>\n"
      << summary_table(summary, spec.backend)
      << "<h2 id=\"breakdown\">By elevation, mesh and material</h2>\n<p>Mean uv error "
      << "(texels) of each technique's best variant over the whole sweep, restricted to one "
      << "elevation, mesh or material; the least of each column in bold.</p>\n"
      << breakdown_html(result.rows) << "<h2 id=\"frontier\">Cost and quality</h2>\n"
      << "<p>Mean uv error against mean technique fetches per pixel. Filled markers, joined by "
      << "the line, are the Pareto frontier: no other variant is both cheaper and more "
      << "accurate. A hollow marker is beaten on both counts by some variant on the line.</p>\n"
      << frontier_svg(summary) << own_shadows_section(spec, result.rows)
      << "<h2 id=\"animations\">Orbit animations</h2>\n"
      << animations_section(spec, result) << "<h2 id=\"views\">Every view</h2>\n"
      << "<p>Per view: the truth (outlined), then each technique's frame beside its uv-error "
      << "heat map on this fixed scale:</p>\n"
      << heat_legend_svg(560) << views_section(spec, result.rows) << "</body></html>\n";
    return h.str();
}

void write_report(const std::filesystem::path& out_dir, const SweepSpec& spec,
                  const SweepResult& result) {
    write_text(out_dir / "results.csv", results_csv(result.rows));
    write_text(out_dir / "results.json", results_json(spec, result).dump(2) + "\n");
    write_text(out_dir / "animations.csv", animations_csv(spec, result));
    write_text(out_dir / "report" / "index.html", report_html(spec, result));
}

}  // namespace parallax
