#include "eval/report_breakdown.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "core/html.hpp"
#include "eval/report.hpp"

namespace parallax {
namespace {

bool moves_texels(const SweepRow& r) {
    return r.parameter.find("shadows") == std::string::npos;
}

std::vector<SweepRow> rows_where(const std::vector<SweepRow>& rows,
                                 const std::function<bool(const SweepRow&)>& keep) {
    std::vector<SweepRow> out;
    std::copy_if(rows.begin(), rows.end(), std::back_inserter(out), keep);
    return out;
}

std::string name_of(const VariantSummary& v) {
    return html_escape(variant_name(v.technique, v.parameter));
}

// One elevation's two picks: the least uv error, and the fewest fetches within kAsGoodFactor of it
// (the same variant when none is cheaper).
struct Picks {
    VariantSummary best;
    VariantSummary cheap;

    bool same_variants(const Picks& o) const {
        return name_of(best) == name_of(o.best) && name_of(cheap) == name_of(o.cheap);
    }
    std::string html() const {
        std::string text = fmt::format(
            "<b>{}</b> ({:.3f} texels mean uv error, {:.1f} fetches "
            "per pixel)",
            name_of(best), best.uv_mean, best.mean_fetches);
        if (name_of(cheap) != name_of(best)) {
            text += fmt::format(
                "; as good within {:.0f} % for fewer fetches: <b>{}</b> ({:.3f} "
                "texels, {:.1f} fetches)",
                100.0 * (kAsGoodFactor - 1.0), name_of(cheap), cheap.uv_mean, cheap.mean_fetches);
        }
        return text;
    }
};

Picks picks(const std::vector<VariantSummary>& summary) {
    Picks p{summary.front(), summary.front()};
    for (const VariantSummary& v : summary) {
        if (v.uv_mean <= kAsGoodFactor * p.best.uv_mean && v.mean_fetches < p.cheap.mean_fetches) {
            p.cheap = v;
        }
    }
    return p;
}

std::string degrees_list(const std::vector<float>& elevations) {
    std::string text;
    for (std::size_t i = 0; i < elevations.size(); ++i) {
        text += (i == 0                       ? ""
                 : i + 1 == elevations.size() ? " and "
                                              : ", ") +
                fmt::format("{:g}&deg;", elevations[i]);
    }
    return text;
}

// Each technique's variant with the least mean uv error over all `rows`, best first.
std::vector<VariantSummary> best_per_technique(const std::vector<SweepRow>& rows) {
    std::vector<VariantSummary> best;
    for (const VariantSummary& v : summarize(rows)) {  // best first: the first of each technique
        if (std::none_of(best.begin(), best.end(),
                         [&](const VariantSummary& b) { return b.technique == v.technique; })) {
            best.push_back(v);
        }
    }
    return best;
}

// One table: a row per technique (`best`: its best variant overall), a column per axis value.
template <class Value>
std::string table(const std::vector<SweepRow>& rows, const std::vector<VariantSummary>& best,
                  const std::string& axis, const std::vector<Value>& values,
                  const std::function<bool(const SweepRow&, const Value&)>& in,
                  const std::function<std::string(const Value&)>& label) {
    std::vector<std::map<std::string, double>> columns;  // variant name -> uv mean
    for (const Value& value : values) {
        std::map<std::string, double> column;
        for (const VariantSummary& v :
             summarize(rows_where(rows, [&](const SweepRow& r) { return in(r, value); }))) {
            column[variant_name(v.technique, v.parameter)] = v.uv_mean;
        }
        columns.push_back(column);
    }
    std::ostringstream h;
    h << "<table class=\"summary breakdown\">\n<thead><tr><th>technique, its best variant</th>";
    for (const Value& value : values) {
        h << "<th>" << label(value) << "</th>";
    }
    h << "</tr></thead>\n<tbody>\n";
    for (const VariantSummary& v : best) {
        const std::string name = variant_name(v.technique, v.parameter);
        h << "<tr><td>" << html_escape(name) << "</td>";
        for (const auto& column : columns) {
            const auto it = column.find(name);
            if (it == column.end()) {
                h << "<td>&mdash;</td>";
                continue;
            }
            double least = it->second;
            for (const VariantSummary& o : best) {
                const auto other = column.find(variant_name(o.technique, o.parameter));
                least = other == column.end() ? least : std::min(least, other->second);
            }
            h << (it->second == least ? fmt::format("<td><b>{:.3f}</b></td>", it->second)
                                      : fmt::format("<td>{:.3f}</td>", it->second));
        }
        h << "</tr>\n";
    }
    h << "</tbody></table>\n";
    return fmt::format("<h3>By {}</h3>\n", axis) + h.str();
}

template <class Value>
std::vector<Value> distinct(const std::vector<SweepRow>& rows,
                            const std::function<Value(const SweepRow&)>& of) {
    std::vector<Value> values;
    for (const SweepRow& r : rows) {
        if (std::find(values.begin(), values.end(), of(r)) == values.end()) {
            values.push_back(of(r));
        }
    }
    return values;
}

// The sweep's elevations, highest first.
std::vector<float> elevations_of(const std::vector<SweepRow>& rows) {
    std::vector<float> elevations =
        distinct<float>(rows, [](const SweepRow& r) { return r.elevation; });
    std::sort(elevations.rbegin(), elevations.rend());
    return elevations;
}

}  // namespace

std::string recommendation_html(const std::vector<SweepRow>& all_rows) {
    const std::vector<SweepRow> rows = rows_where(all_rows, moves_texels);
    if (rows.empty()) {
        return "";
    }
    const std::vector<float> elevations = elevations_of(rows);
    // Consecutive elevations with the same picks are one sentence, with the first one's numbers.
    std::vector<std::pair<std::vector<float>, Picks>> sentences;
    for (const float e : elevations) {
        const Picks p =
            picks(summarize(rows_where(rows, [&](const SweepRow& r) { return r.elevation == e; })));
        if (!sentences.empty() && sentences.back().second.same_variants(p)) {
            sentences.back().first.push_back(e);
        } else {
            sentences.push_back({{e}, p});
        }
    }
    std::ostringstream h;
    h << "<ul class=\"recommendation\">\n";
    for (const auto& [group, p] : sentences) {
        h << "<li>At " << degrees_list(group) << ": " << p.html() << ".</li>\n";
    }
    h << "</ul>\n";
    return h.str();
}

std::string breakdown_html(const std::vector<SweepRow>& all_rows) {
    const std::vector<SweepRow> rows = rows_where(all_rows, moves_texels);
    if (rows.empty()) {
        return "";
    }
    const std::vector<float> elevations = elevations_of(rows);
    const std::vector<std::string> meshes =
        distinct<std::string>(rows, [](const SweepRow& r) { return r.mesh; });
    const std::vector<std::string> materials =
        distinct<std::string>(rows, [](const SweepRow& r) { return r.material; });
    const std::vector<VariantSummary> best = best_per_technique(rows);
    return table<float>(
               rows, best, "elevation", elevations,
               [](const SweepRow& r, const float& e) { return r.elevation == e; },
               [](const float& e) { return fmt::format("{:g}&deg;", e); }) +
           table<std::string>(
               rows, best, "mesh", meshes,
               [](const SweepRow& r, const std::string& m) { return r.mesh == m; },
               [](const std::string& m) { return html_escape(m); }) +
           table<std::string>(
               rows, best, "material", materials,
               [](const SweepRow& r, const std::string& m) { return r.material == m; },
               [](const std::string& m) { return html_escape(m); });
}

}  // namespace parallax
