#include "support/tangent_check.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace rubdyn::test {

void expect_tangents_match(const ForceElement& e, const KinematicState& s, const Vector& q,
                           const Vector& v, double scale_q, double scale_v) {
  ForceContribution c, cp, cm;
  e.evaluate(s, q, v, c);
  ASSERT_TRUE(c.active);
  const Index n = q.size();
  const double fscale = std::max(c.force.cwiseAbs().maxCoeff(), 1e-300);
  for (Index j = 0; j < n; ++j) {
    for (int which = 0; which < 2; ++which) {
      const double h = 1e-5 * (which == 0 ? scale_q : scale_v);
      Vector qp = q, qm = q, vp = v, vm = v;
      if (which == 0) {
        qp[j] += h;
        qm[j] -= h;
      } else {
        vp[j] += h;
        vm[j] -= h;
      }
      e.evaluate(s, qp, vp, cp);
      e.evaluate(s, qm, vm, cm);
      const Vector fd = (cp.force - cm.force) / (2 * h);
      const Vector an = which == 0 ? Vector(c.d_force_d_q.col(j)) : Vector(c.d_force_d_qdot.col(j));
      const double dscale = fscale / (which == 0 ? scale_q : scale_v);
      const Vector allowed = 1e-6 * an.cwiseAbs().array() + 1e-9 * dscale;
      EXPECT_TRUE(((fd - an).cwiseAbs().array() <= allowed.array()).all())
          << e.kind() << (which == 0 ? " d/dq" : " d/dqdot") << " column " << j << "\nfd "
          << fd.transpose() << "\nan " << an.transpose();
    }
  }
}

}  // namespace rubdyn::test
