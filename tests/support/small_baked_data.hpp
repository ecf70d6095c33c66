// Small deterministic bakes of every data kind a scene's technique reads, for tests that render
// any technique (golden images, sweeps): each kind's small baker is coarse and takes milliseconds,
// so such tests pin plumbing and the renderer, not the bake's accuracy.
#pragma once

#include "core/data_kinds.hpp"
#include "core/scene.hpp"
#include "core/techniques.hpp"
#include "support/small_vdm.hpp"

namespace parallax::testing {

// Attaches a small bake of each kind scene.description.technique reads (none for a technique
// that reads the material only). A new DataKind must add its case (-Werror=switch).
inline void attach_small_baked_data(Scene& scene) {
    const TechniqueInfo& technique = technique_info(scene.description.technique);
    for (const DataKindInfo& kind : all_data_kinds()) {
        if (!technique.reads(kind.id)) {
            continue;
        }
        switch (kind.id) {
            case DataKind::vdm:
                attach_small_vdm(scene);
                break;
        }
    }
}

}  // namespace parallax::testing
