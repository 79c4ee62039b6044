#include "rubdyn/analysis/section_forces.hpp"

#include <fmt/format.h>

#include "rubdyn/core/error.hpp"
#include "rubdyn/elements/timoshenko_shaft.hpp"

namespace rubdyn {
namespace {

// The global DOFs of an element's nodes, 6 per node.
std::vector<Index> element_dofs(const Element& e) {
  std::vector<Index> dofs;
  for (Index n : e.nodes())
    for (int d = 0; d < kDofsPerNode; ++d) dofs.push_back(n * kDofsPerNode + d);
  return dofs;
}

template <class V>
V gather(const V& all, const std::vector<Index>& dofs) {
  V out(static_cast<Index>(dofs.size()));
  for (std::size_t i = 0; i < dofs.size(); ++i) out[static_cast<Index>(i)] = all[dofs[i]];
  return out;
}

// The end sections from the element's nodal forces f (12 entries, node 0 then node 1).
template <class Resultant, class V>
ShaftSectionForces<Resultant> sections(const RotorModel& model, std::size_t k, const V& f) {
  const Element& e = *model.elements()[k];
  const Index a = e.nodes()[0], b = e.nodes()[1];
  const bool forward =
      model.nodes()[static_cast<std::size_t>(a)].z <= model.nodes()[static_cast<std::size_t>(b)].z;
  const Index start_local = forward ? 0 : kDofsPerNode, end_local = kDofsPerNode - start_local;
  ShaftSectionForces<Resultant> s;
  s.element = k;
  s.start = forward ? a : b;
  s.end = forward ? b : a;
  s.at_start = -f.template segment<6>(start_local);
  s.at_end = f.template segment<6>(end_local);
  return s;
}

bool is_shaft(const Element& e) { return dynamic_cast<const TimoshenkoShaft*>(&e) != nullptr; }

}  // namespace

std::vector<ShaftSectionForces<SectionResultant>> static_section_forces(
    const RotorModel& model, const Vector& q, const Eigen::Vector3d& gravity) {
  if (q.size() != model.dof_count())
    throw ModelError(fmt::format("section forces: {} displacements for a model of {} DOFs",
                                 q.size(), model.dof_count()));
  std::vector<ShaftSectionForces<SectionResultant>> out;
  for (std::size_t k = 0; k < model.elements().size(); ++k) {
    const Element& e = *model.elements()[k];
    if (!is_shaft(e)) continue;
    const std::vector<Index> dofs = element_dofs(e);
    Vector field = Vector::Zero(e.local_size());
    for (Index i = 0; i < e.local_size(); i += kDofsPerNode) field.segment<3>(i) = gravity;
    const Vector f = e.stiffness() * gather(q, dofs) - e.mass() * field;
    out.push_back(sections<SectionResultant>(model, k, f));
  }
  return out;
}

HarmonicSectionForcesResult harmonic_section_forces(const RotorModel& model,
                                                    const LinearRotorSystem& system,
                                                    const ComplexVector& amplitudes,
                                                    double frequency, double spin_speed) {
  if (amplitudes.size() != model.dof_count())
    throw ModelError(fmt::format("section forces: {} amplitudes for a model of {} DOFs",
                                 amplitudes.size(), model.dof_count()));
  HarmonicSectionForcesResult out;
  const DampingSpec& damping = model.damping();
  out.modal_damping_left_out = std::holds_alternative<ModalDamping>(damping);
  const Complex iw(0.0, frequency);
  for (std::size_t k = 0; k < model.elements().size(); ++k) {
    const Element& e = *model.elements()[k];
    if (!is_shaft(e)) continue;
    const Matrix m = e.mass(), kk = e.stiffness();
    Matrix c = e.damping();
    if (const auto* r = std::get_if<RayleighDamping>(&damping)) c += r->alpha * m + r->beta * kk;
    if (system.damping_reference_frequency) {
      const auto* s = std::get_if<StructuralDamping>(&damping);
      const double g =
          e.loss_factor() + (s != nullptr && e.carries_structural_damping() ? s->g : 0);
      c += (g / *system.damping_reference_frequency) * kk;
    }
    const int spool = model.element_spool(k);
    if (spool != kNoSpool && e.spins())
      c +=
          spin_speed * model.spools()[static_cast<std::size_t>(spool)].speed_ratio * e.gyroscopic();
    const Eigen::MatrixXcd dynamic = (kk - frequency * frequency * m).cast<Complex>() + iw * c;
    const ComplexVector f = dynamic * gather(amplitudes, element_dofs(e));
    out.elements.push_back(sections<HarmonicSectionResultant>(model, k, f));
  }
  return out;
}

}  // namespace rubdyn
