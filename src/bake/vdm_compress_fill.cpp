#include "bake/vdm_compress_fill.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace parallax {

void vdm_fill_no_hits(const VdmRawTable& table, int first, int count, float* out) {
    const VdmLayout& layout = table.layout;
    const std::size_t columns = std::size_t(layout.column_count());
    const int polar = layout.polar_count;
    for (int row = 0; row < count; ++row) {
        const float* in = table.depth_fraction.data() + std::size_t(first + row) * columns;
        float* filled = out + std::size_t(row) * columns;
        // Polar samples of one (φ, c) are adjacent: column(k, j, i) has k innermost.
        for (std::size_t run = 0; run < columns; run += std::size_t(polar)) {
            int first_hit = 0;
            while (first_hit < polar && in[run + std::size_t(first_hit)] == kVdmNoHit) {
                ++first_hit;
            }
            float last = first_hit < polar ? in[run + std::size_t(first_hit)] : 0.0f;
            for (std::size_t k = 0; k < std::size_t(polar); ++k) {
                if (in[run + k] != kVdmNoHit) {
                    last = in[run + k];
                }
                filled[run + k] = last;
            }
        }
    }
}

vdm_svd::RowMatrixXf vdm_fill_no_hits(const VdmRawTable& table) {
    vdm_svd::RowMatrixXf filled(table.layout.texel_count(), table.layout.column_count());
    tbb::parallel_for(tbb::blocked_range<int>(0, table.layout.texel_count()),
                      [&](const tbb::blocked_range<int>& texels) {
                          vdm_fill_no_hits(table, texels.begin(), texels.end() - texels.begin(),
                                           filled.data() + std::size_t(texels.begin()) *
                                                               std::size_t(filled.cols()));
                      });
    return filled;
}

vdm_svd::RowBlocks vdm_filled_rows(const VdmRawTable& table,
                                   const Eigen::RowVectorXf* column_weights) {
    const Eigen::Index columns = table.layout.column_count();
    return {table.layout.texel_count(), columns,
            [&table, column_weights, columns](Eigen::Index first, Eigen::Index count,
                                              std::vector<float>& buffer) {
                buffer.resize(std::size_t(count * columns));
                vdm_fill_no_hits(table, int(first), int(count), buffer.data());
                Eigen::Map<vdm_svd::RowMatrixXf> block(buffer.data(), count, columns);
                if (column_weights != nullptr) {
                    block.array().rowwise() *= column_weights->array();
                }
                return vdm_svd::RowBlock(buffer.data(), count, columns);
            }};
}

}  // namespace parallax
