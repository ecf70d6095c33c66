// Small deterministic bakes of every data kind a scene's technique reads, for tests that render
// any technique (golden images, sweeps): each kind's small baker is coarse and takes milliseconds,
// so such tests pin plumbing and the renderer, not the bake's accuracy.
#pragma once

#include "core/data_kinds.hpp"
#include "core/scene.hpp"
#include "core/techniques.hpp"
#include "support/small_cone_map.hpp"
#include "support/small_distance.hpp"
#include "support/small_horizon_map.hpp"
#include "support/small_max_pyramid.hpp"
#include "support/small_vdm.hpp"

namespace parallax::testing {

// A small bake of `kind` for the scene's material and depth. A new DataKind must add its case
// (-Werror=switch).
inline void attach_small(DataKind kind, Scene& scene) {
    switch (kind) {
        case DataKind::vdm:
            attach_small_vdm(scene);
            break;
        case DataKind::distance:
            attach_small_distance(scene);
            break;
        case DataKind::maxmip:
            attach_max_pyramid(scene);
            break;
        case DataKind::cone:
            attach_cone_map(scene);
            break;
        case DataKind::relaxed_cone:
            attach_relaxed_cone_map(scene);
            break;
        case DataKind::horizon:
            attach_horizon_map(scene);
            break;
    }
}

// Attaches a small bake of each kind the scene reads (scene_data_kinds: none for a technique
// that reads the material only, without the horizon map's shadows).
inline void attach_small_baked_data(Scene& scene) {
    const DataKinds kinds = scene_data_kinds(scene.description);
    for (const DataKindInfo& kind : all_data_kinds()) {
        if ((kinds & data_kind_bit(kind.id)) != 0) {
            attach_small(kind.id, scene);
        }
    }
}

// Every kind, for tests that render every technique from one scene.
inline void attach_every_small_baked_data(Scene& scene) {
    for (const DataKindInfo& kind : all_data_kinds()) {
        attach_small(kind.id, scene);
    }
}

}  // namespace parallax::testing
