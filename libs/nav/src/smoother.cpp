// Fixed-interval Rauch-Tung-Striebel smoother on the error state (docs/nav.md "Smoother"):
//   C_k = P_k|k Phi_k+1' P_k+1|k^-1,  dx_k = C_k (x_k+1|N boxminus x_k+1|k),
//   x_k|N = x_k|k boxplus dx_k,       P_k|N = P_k|k + C_k (P_k+1|N - P_k+1|k) C_k'.
// Between nodes the samples are re-integrated from the smoothed node with the smoothed biases and
// the mismatch at the next node is spread linearly over the block.
#include <Eigen/Cholesky>

#include "prepared.hpp"

namespace bbx::nav::detail {

SmoothedRun run_smoother(const Prepared&, const ForwardRun& fwd) {
  const std::size_t m = fwd.nodes.size();
  SmoothedRun out;
  out.nodes.resize(m);
  out.p_nodes.resize(m);
  out.nodes[m - 1] = fwd.nodes[m - 1].filtered;
  out.p_nodes[m - 1] = fwd.nodes[m - 1].p_filt;
  Cov p_next = fwd.nodes[m - 1].p_filt.unpack();  // P_k+1|N
  for (std::size_t k = m - 1; k-- > 0;) {
    const Node& cur = fwd.nodes[k];
    const Node& nxt = fwd.nodes[k + 1];
    const Cov p_filt = cur.p_filt.unpack(), p_pred = nxt.p_pred.unpack();
    const Eigen::LDLT<Cov> ldlt(p_pred);
    if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) {
      ++out.fallbacks;
      out.nodes[k] = cur.filtered;
      out.p_nodes[k] = cur.p_filt;
      p_next = p_filt;
      continue;
    }
    // Phi P_k|k = (P_k|k Phi')' by symmetry, so C' = P_k+1|k^-1 (Phi P_k|k).
    const Cov C = ldlt.solve(nxt.phi.apply(p_filt)).transpose();
    out.nodes[k] = inject(cur.filtered, C * difference(out.nodes[k + 1], nxt.predicted));
    // lazyProduct: coefficient loops beat Eigen's blocked GEMM at 21 x 21.
    const Cov p = p_filt + C.lazyProduct(Cov((p_next - p_pred).lazyProduct(C.transpose())));
    p_next = 0.5 * (p + p.transpose());
    out.p_nodes[k] = PackedCov(p_next);
  }
  return out;
}

void smoothed_block_states(const Prepared& in, const ForwardRun& fwd, const SmoothedRun& sm, std::size_t k,
                           std::vector<Nominal>& out) {
  const std::size_t a = fwd.nodes[k - 1].sample, b = fwd.nodes[k].sample;
  out.clear();
  Nominal x = sm.nodes[k - 1];
  for (std::size_t i = a + 1; i <= b; ++i) {
    integrate(x, 0.5 * (in.gyro[i - 1] + in.gyro[i]), 0.5 * (in.accel[i - 1] + in.accel[i]),
              in.t_s[i] - in.t_s[i - 1], in.earth);
    out.push_back(x);
  }
  const Err d = difference(sm.nodes[k], x);
  const double len = static_cast<double>(b - a);
  for (std::size_t i = a + 1; i <= b; ++i) out[i - a - 1] = inject(out[i - a - 1], d * (static_cast<double>(i - a) / len));
}

}  // namespace bbx::nav::detail
