#include "dynamics/unknowns_lu.hpp"

#include <cassert>

namespace steadyturn::dynamics {

void UnknownsLU::compute(const Model& m, const UnknownsMatrix& J) {
    eliminated_ = !is_rigid(eom_detail::tyre_of(m, 0)) && !is_rigid(eom_detail::tyre_of(m, 1));
    if (!eliminated_) {
        full_.compute(J);
        return;
    }
    assert((J.bottomRightCorner<kTyreRows, kTyreRows>().isIdentity(0.0)));
    kept_tyre_ = J.topRightCorner<kKept, kTyreRows>();
    tyre_kept_ = J.bottomLeftCorner<kTyreRows, kKept>();
    // The Schur complement of the identity block, J_kk − J_kt J_tk; J_tk is
    // non-zero only in the two load columns.
    Eigen::Matrix<double, kKept, kKept> reduced = J.topLeftCorner<kKept, kKept>();
    for (int load : {kLoadRear, kLoadFront}) {
        for (int t = 0; t < kTyreRows; ++t) reduced.col(load) -= kept_tyre_.col(t) * tyre_kept_(t, load);
    }
    reduced_.compute(reduced);
}

}  // namespace steadyturn::dynamics
