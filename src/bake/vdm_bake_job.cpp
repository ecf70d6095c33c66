#include "bake/vdm_bake_job.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <tbb/task_arena.h>

namespace parallax::vdm_bake {

// One table texel of slack around every region, beyond the ray's exact reach (uv units per
// texel: 1 / size), and the cell diagonal the region test and the vertices add on each side.
double region_margin(const VdmLayout& layout) {
    return 1.0 / double(layout.size);
}
double region_border(const VdmLayout& layout, double cell) {
    return region_margin(layout) + std::sqrt(2.0) * cell;
}

// The depth a ray must reach below the top to have left the facets of the shell: the shell
// plus the facets' chordal sag at this curvature.
double shell_depth(double curvature, double cell, double depth_scale) {
    return depth_scale + facet_sag(curvature, cell, depth_scale);
}

// Extent in a (arclength along w) of the texel centres' hull [h, 1 - h]^2 at azimuth w.
double hull_extent(const VdmLayout& layout, glm::dvec2 w) {
    const double side = 1.0 - 1.0 / double(layout.size);
    return side * (std::fabs(w.x) + std::fabs(w.y));
}

// The widest slab (arclength of ray origins) whose mesh, with the rays' reach and the
// borders, spans less than half the circumference; +infinity on the flat base.
double max_slab_width(const VdmLayout& layout, double curvature, double cell) {
    if (curvature == 0.0) {
        return HUGE_VAL;
    }
    const double s = double(layout.depth_scale);
    const double reach =
        reach_arclength(curvature, shell_depth(curvature, cell, s), double(layout.max_polar));
    return 0.999 * kMaxSpanTurns * 2.0 * kPi / std::fabs(curvature) - reach -
           2.0 * region_border(layout, cell);
}

namespace {

class JobRunner {
  public:
    JobRunner(const BakeInputs& in, const Job& job) : in_(in), job_(job) {
        const VdmLayout& l = in.layout;
        c_ = double(l.curvature(job.curvature));
        const double phi = double(l.azimuth(job.azimuth));
        w_ = glm::dvec2(std::cos(phi), std::sin(phi));
        s_ = double(l.depth_scale);
        depth_ = shell_depth(c_, in.grid.cell, s_);
        sag_ = facet_sag(c_, in.grid.cell, s_);
        region_.curvature = c_;
        region_.w = c_ == 0.0 ? glm::dvec2(1.0, 0.0) : w_;
        region_.hull_lo = 0.5 / double(l.size);
        region_.hull_hi = 1.0 - region_.hull_lo;
        region_.reach = reach_arclength(c_, depth_, double(l.max_polar));
        region_.margin = region_margin(l);
        if (c_ == 0.0) {
            region_.all_directions = true;
            a_lo_ = -HUGE_VAL;
            a_hi_ = HUGE_VAL;
            return;
        }
        // Slabs of equal width over the texel centres' a (from the tile centre).
        const double extent = hull_extent(l, w_);
        const double lo = -0.5 * extent;
        const double width = extent / double(job.slabs);
        a_lo_ = lo + width * double(job.slab);
        a_hi_ = lo + width * double(job.slab + 1);
        // The mesh origin in the middle of its span [a_lo - reach - border, a_hi + border].
        region_.a_offset = 0.5 * (a_lo_ + a_hi_ - region_.reach);
        region_.a_lo = a_lo_ - region_.a_offset;
        region_.a_hi = a_hi_ - region_.a_offset;
    }

    void run() {
        std::unique_ptr<BentMesh> own;
        const BentMesh* mesh = in_.flat_mesh;
        if (c_ != 0.0) {
            // Isolated: while Embree's build waits for its own tasks, this thread must not
            // pick up another job (and hold a second mesh).
            tbb::this_task_arena::isolate(
                [&] { own = std::make_unique<BentMesh>(in_.device, in_.grid, region_); });
            in_.counters.builds += 1;
            in_.counters.triangles += own->triangle_count();
            mesh = own.get();
        }
        mesh_ = mesh;
        rtcInitIntersectContext(&context_);
        make_polar_table();
        const int size = in_.layout.size;
        // Packets of neighbouring texels of a row in the slab: their rays at one θ are nearly
        // parallel and start close together, the case Embree's packet traversal is fast for.
        for (int y = 0; y < size && !in_.counters.cancel.load(); ++y) {
            Packet packet;
            std::int64_t done = 0;
            for (int x = 0; x < size; ++x) {
                const glm::dvec2 uv0((double(x) + 0.5) / size, (double(y) + 0.5) / size);
                if (!in_slab(glm::dot(uv0 - region_.centre, w_))) {
                    continue;
                }
                packet.texel[packet.count] = y * size + x;
                packet.start[packet.count] = start(uv0);
                if (++packet.count == kLanes) {
                    trace(packet);
                    packet.count = 0;
                }
                ++done;
            }
            if (packet.count > 0) {
                trace(packet);
            }
            in_.counters.texels_done += done;
        }
        in_.counters.rays += rays_;
        in_.counters.hits_after_miss += hits_after_miss_;
    }

  private:
    // Embree's 16-wide packets (AVX-512 where the CPU has it; two 8-wide halves on AVX2):
    // measured faster than single rays, 4 or 8 (docs/techniques/vdm_bake.md).
    static constexpr int kLanes = 16;

    // The ray origin and the local frame at a texel centre, in the mesh's frame.
    struct Start {
        glm::dvec3 p0;
        glm::dvec3 tangent;  // X' (toward +w)
        glm::dvec3 normal;   // N'
        double a0 = 0.0;     // flat arclength of the origin (mesh frame)
    };

    struct Packet {
        int count = 0;
        int texel[kLanes] = {};
        Start start[kLanes];
    };

    // What a ray at polar angle θ needs besides its origin.
    struct Polar {
        double sin = 0.0;
        double cos = 1.0;
        double tan = 0.0;
        double reach = 0.0;  // from the origin on the top to where it leaves the shell
        double lift = 0.0;   // how far back along the view the origin moves
    };

    // Whether the texel whose centre has arclength a (from the tile centre) belongs to this
    // job's slab; the first and last slabs take everything beyond their outer edge, so rounding
    // cannot drop a texel.
    bool in_slab(double a) const {
        if (c_ == 0.0) {
            return true;
        }
        const bool above_lo = job_.slab == 0 || a >= a_lo_;
        const bool below_hi = job_.slab == job_.slabs - 1 || a < a_hi_;
        return above_lo && below_hi;
    }

    Start start(glm::dvec2 uv0) const {
        Start st;
        if (c_ == 0.0) {
            // The flat mesh lives in (u, v, N) about the tile centre.
            st.p0 = glm::dvec3(uv0 - region_.centre, 0.0);
            st.tangent = glm::dvec3(w_, 0.0);
            st.normal = glm::dvec3(0.0, 0.0, 1.0);
            st.a0 = glm::dot(uv0 - region_.centre, w_);
            return st;
        }
        st.a0 = region_.flat_a(uv0);
        st.p0 = bend(st.a0, region_.flat_b(uv0), 0.0, c_);
        const LocalFrame f = frame_at(st.a0, c_);
        st.tangent = f.tangent;
        st.normal = f.normal;
        return st;
    }

    // How far back along the view the origin moves: on a concave base the top's facets bulge
    // toward the eye by up to their sag, so the origin must clear them (the sag over the
    // view's cosine, at most R cos θ, where the backward line is closest to the axis);
    // elsewhere only float rounding (1e-6 uv).
    double lift(double cos_theta) const {
        if (c_ >= 0.0) {
            return 1e-6;
        }
        return std::min((sag_ + 1e-6) / std::max(cos_theta, 1e-6), cos_theta / std::fabs(c_));
    }

    Polar polar(double theta) const {
        Polar p;
        p.sin = std::sin(theta);
        p.cos = std::cos(theta);
        p.tan = std::tan(theta);
        p.reach = ray_reach(c_, depth_, theta);
        p.lift = lift(p.cos);
        return p;
    }

    void make_polar_table() {
        const VdmLayout& l = in_.layout;
        polar_.resize(std::size_t(l.polar_count));
        for (int k = 0; k < l.polar_count; ++k) {
            polar_[std::size_t(k)] = polar(double(l.polar_angle(k)));
        }
    }

    // Lane `lane` of a packet: the ray from st.p0 along -view, its origin moved back along
    // the view by the lift (tnear 0, tfar lift + reach).
    template <class Ray>
    static void set_lane(Ray& r, int lane, const Start& st, const Polar& p) {
        const glm::dvec3 view = p.sin * st.tangent + p.cos * st.normal;
        const glm::dvec3 o = st.p0 + view * p.lift;
        r.org_x[lane] = float(o.x);
        r.org_y[lane] = float(o.y);
        r.org_z[lane] = float(o.z);
        r.dir_x[lane] = float(-view.x);
        r.dir_y[lane] = float(-view.y);
        r.dir_z[lane] = float(-view.z);
        r.tnear[lane] = 0.0f;
        r.tfar[lane] = float(p.lift + p.reach);
        r.time[lane] = 0.0f;
        r.mask[lane] = 0xFFFFFFFFu;
        r.id[lane] = 0u;
        r.flags[lane] = 0u;
    }

    void trace(const Packet& packet) {
        const VdmLayout& l = in_.layout;
        // Embree reads the mask as one 16-wide vector, so it needs the packet's alignment;
        // unaligned it faults (found by the ASan build, whose stack layout differs).
        alignas(alignof(RTCRayHit16)) int valid[kLanes];
        for (int lane = 0; lane < kLanes; ++lane) {
            valid[lane] = lane < packet.count ? -1 : 0;
        }
        int first_miss[kLanes];
        std::fill(first_miss, first_miss + kLanes, -1);
        // The straight-down ray is the same for every azimuth: the azimuth-0 job casts it and
        // the bake copies it to the others.
        for (int k = job_.azimuth == 0 ? 0 : 1; k < l.polar_count; ++k) {
            const Polar& p = polar_[std::size_t(k)];
            RTCRayHit16 rh;
            for (int lane = 0; lane < kLanes; ++lane) {
                set_lane(rh.ray, lane, packet.start[lane < packet.count ? lane : 0], p);
                rh.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
                rh.hit.primID[lane] = RTC_INVALID_GEOMETRY_ID;
            }
            rtcIntersect16(valid, mesh_->scene(), &context_, &rh);
            rays_ += packet.count;
            const int column = l.column(k, job_.azimuth, job_.curvature);
            for (int lane = 0; lane < packet.count; ++lane) {
                const float t = depth_fraction(rh, lane, packet.start[lane], p, k == 0);
                in_.table
                    .depth_fraction[std::size_t(packet.texel[lane]) * l.column_count() + column] =
                    t;
                if (t == kVdmNoHit) {
                    first_miss[lane] = first_miss[lane] < 0 ? k : first_miss[lane];
                } else if (first_miss[lane] >= 0) {
                    ++hits_after_miss_;  // not monotone in θ: counted, kept as cast
                }
            }
        }
        if (c_ > 0.0) {
            silhouettes(packet, valid, first_miss);
        }  // else every ray hits: θ_max stays π/2
    }

    // t of lane `lane` (vdm_table.hpp), or kVdmNoHit.
    float depth_fraction(const RTCRayHit16& rh, int lane, const Start& st, const Polar& p,
                         bool straight) const {
        if (rh.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) {
            return kVdmNoHit;
        }
        if (straight) {
            // Straight down: the depth of the hit below the top, in units of s.
            return float(std::max(0.0, (double(rh.ray.tfar[lane]) - p.lift) / s_));
        }
        // uv_hit = uv0 - t s tan θ w: t from the hit's flat arclength. A hit behind the
        // origin (a facet bulging above the top) is the top itself: t = 0.
        const glm::dvec2 uv = mesh_->flat_uv(rh.hit.primID[lane], rh.hit.u[lane], rh.hit.v[lane]);
        const double a_hit = c_ == 0.0 ? glm::dot(uv - region_.centre, w_) : region_.flat_a(uv);
        return float(std::max(0.0, (st.a0 - a_hit) / (s_ * p.tan)));
    }

    // Convex: bisects each lane's last hitting angle between its last polar sample that hits
    // and the first that misses, or between max_polar and grazing if none misses. Only
    // hit or miss matters: occlusion rays.
    void silhouettes(const Packet& packet, const int* valid, const int* first_miss) {
        const VdmLayout& l = in_.layout;
        double lo[kLanes];
        double hi[kLanes];
        for (int lane = 0; lane < kLanes; ++lane) {
            const int k = first_miss[lane];
            lo[lane] = k > 0 ? double(l.polar_angle(k - 1)) : (k == 0 ? 0.0 : double(l.max_polar));
            hi[lane] = k >= 0 ? double(l.polar_angle(k)) : kHalfPi;
        }
        for (int step = 0; step < in_.options.silhouette_steps; ++step) {
            RTCRay16 r;
            for (int lane = 0; lane < kLanes; ++lane) {
                const int from = lane < packet.count ? lane : 0;
                set_lane(r, lane, packet.start[from], polar(0.5 * (lo[from] + hi[from])));
            }
            rtcOccluded16(valid, mesh_->scene(), &context_, &r);
            rays_ += packet.count;
            for (int lane = 0; lane < packet.count; ++lane) {
                const double mid = 0.5 * (lo[lane] + hi[lane]);
                // Embree sets tfar to -inf on an occluded ray.
                (r.tfar[lane] < 0.0f ? lo[lane] : hi[lane]) = mid;
            }
        }
        for (int lane = 0; lane < packet.count; ++lane) {
            in_.table.max_polar[std::size_t(packet.texel[lane]) * l.silhouette_column_count() +
                                l.silhouette_column(job_.azimuth, job_.curvature)] =
                float(lo[lane]);
        }
    }

    const BakeInputs& in_;
    Job job_;
    double c_ = 0.0;          // curvature, 1/uv
    glm::dvec2 w_{1.0, 0.0};  // the azimuth's direction in uv
    double s_ = 0.0;          // shell depth, uv
    double depth_ = 0.0;      // s plus the facets' sag: where rays stop
    double sag_ = 0.0;
    double a_lo_ = 0.0;  // the slab's texel centres' a, from the tile centre
    double a_hi_ = 0.0;
    MeshRegion region_;
    const BentMesh* mesh_ = nullptr;
    RTCIntersectContext context_{};
    std::vector<Polar> polar_;  // per polar sample
    std::int64_t rays_ = 0;
    std::int64_t hits_after_miss_ = 0;
};

}  // namespace

void run_job(const BakeInputs& inputs, const Job& job) {
    JobRunner(inputs, job).run();
}

}  // namespace parallax::vdm_bake
