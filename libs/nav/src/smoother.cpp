// Fixed-interval Rauch-Tung-Striebel smoother on the error state (docs/nav.md "Smoother"):
//   C_k = P_k|k Phi_k+1' P_k+1|k^-1,  dx_k = C_k (x_k+1|N boxminus x_k+1|k),
//   x_k|N = x_k|k boxplus dx_k,       P_k|N = P_k|k + C_k (P_k+1|N - P_k+1|k) C_k'.
// Between nodes the samples are re-integrated from the smoothed node with the smoothed biases and
// the mismatch at the next node is spread linearly over the block.
#include <Eigen/Cholesky>

#include "prepared.hpp"

namespace bbx::nav::detail {

SmoothedRun run_smoother(const Prepared& in, const ForwardRun& fwd) {
  const std::size_t m = fwd.nodes.size();
  SmoothedRun out;
  std::vector<Nominal> xs(m);
  out.p_nodes.resize(m);
  xs[m - 1] = fwd.nodes[m - 1].filtered;
  out.p_nodes[m - 1] = fwd.nodes[m - 1].p_filt;
  for (std::size_t k = m - 1; k-- > 0;) {
    const Node& cur = fwd.nodes[k];
    const Node& nxt = fwd.nodes[k + 1];
    const Eigen::LDLT<Cov> ldlt(nxt.p_pred);
    if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) {
      ++out.fallbacks;
      xs[k] = cur.filtered;
      out.p_nodes[k] = cur.p_filt;
      continue;
    }
    const Cov C = ldlt.solve(nxt.phi * cur.p_filt).transpose();
    xs[k] = inject(cur.filtered, C * difference(xs[k + 1], nxt.predicted));
    Cov p = cur.p_filt + C * (out.p_nodes[k + 1] - nxt.p_pred) * C.transpose();
    out.p_nodes[k] = 0.5 * (p + p.transpose());
  }

  out.states.resize(in.t_s.size());
  out.states[0] = xs[0];
  std::vector<Nominal> seg;
  for (std::size_t k = 0; k + 1 < m; ++k) {
    const std::size_t a = fwd.nodes[k].sample, b = fwd.nodes[k + 1].sample;
    Nominal x = xs[k];
    seg.clear();
    for (std::size_t i = a + 1; i <= b; ++i) {
      integrate(x, 0.5 * (in.gyro[i - 1] + in.gyro[i]), 0.5 * (in.accel[i - 1] + in.accel[i]),
                in.t_s[i] - in.t_s[i - 1], in.earth);
      seg.push_back(x);
    }
    const Err d = difference(xs[k + 1], x);
    const double len = static_cast<double>(b - a);
    for (std::size_t i = a + 1; i <= b; ++i)
      out.states[i] = inject(seg[i - a - 1], d * (static_cast<double>(i - a) / len));
  }
  return out;
}

}  // namespace bbx::nav::detail
