#include "bake/vdm_compress_fill.hpp"

#include <algorithm>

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

VdmFreeEntries vdm_free_entries(const VdmRawTable& table) {
    const std::size_t columns = std::size_t(table.layout.column_count());
    VdmFreeEntries entries;
    entries.row_start.reserve(std::size_t(table.layout.texel_count()) + 1);
    std::vector<float> filled(columns);
    for (int texel = 0; texel < table.layout.texel_count(); ++texel) {
        entries.row_start.push_back(std::int64_t(entries.column.size()));
        const float* row = table.depth_fraction.data() + std::size_t(texel) * columns;
        vdm_fill_no_hits(table, texel, 1, filled.data());
        for (std::size_t column = 0; column < columns; ++column) {
            if (row[column] == kVdmNoHit) {
                entries.column.push_back(int(column));
                entries.value.push_back(filled[column]);
            }
        }
    }
    entries.row_start.push_back(std::int64_t(entries.column.size()));
    return entries;
}

void vdm_refit_free_entries(VdmFreeEntries& entries, const Eigen::MatrixXf& weights,
                            const Eigen::MatrixXf& functions) {
    tbb::parallel_for(
        tbb::blocked_range<Eigen::Index>(0, weights.rows()),
        [&](const tbb::blocked_range<Eigen::Index>& texels) {
            for (Eigen::Index texel = texels.begin(); texel < texels.end(); ++texel) {
                const Eigen::RowVectorXf w = weights.row(texel);  // contiguous for the dots
                for (std::int64_t i = entries.row_start[std::size_t(texel)];
                     i < entries.row_start[std::size_t(texel) + 1]; ++i) {
                    float& value = entries.value[std::size_t(i)];
                    const float fit = w.dot(functions.col(entries.column[std::size_t(i)]));
                    value += kVdmRefitOverRelaxation * (fit - value);
                }
            }
        });
}

vdm_svd::RowBlocks vdm_filled_rows(const VdmRawTable& table,
                                   const Eigen::RowVectorXf* column_weights,
                                   const VdmFreeEntries* free) {
    const Eigen::Index columns = table.layout.column_count();
    return {table.layout.texel_count(), columns,
            [&table, column_weights, free, columns](Eigen::Index first, Eigen::Index count,
                                                    std::vector<float>& buffer) {
                buffer.resize(std::size_t(count * columns));
                if (free == nullptr) {
                    vdm_fill_no_hits(table, int(first), int(count), buffer.data());
                } else {
                    // The free values cover every no-hit entry: the raw rows, then those.
                    std::copy_n(table.depth_fraction.data() + std::size_t(first * columns),
                                buffer.size(), buffer.data());
                    for (Eigen::Index row = 0; row < count; ++row) {
                        float* filled = buffer.data() + std::size_t(row * columns);
                        for (std::int64_t i = free->row_start[std::size_t(first + row)];
                             i < free->row_start[std::size_t(first + row) + 1]; ++i) {
                            filled[free->column[std::size_t(i)]] = free->value[std::size_t(i)];
                        }
                    }
                }
                Eigen::Map<vdm_svd::RowMatrixXf> block(buffer.data(), count, columns);
                if (column_weights != nullptr) {
                    block.array().rowwise() *= column_weights->array();
                }
                return vdm_svd::RowBlock(buffer.data(), count, columns);
            }};
}

}  // namespace parallax
