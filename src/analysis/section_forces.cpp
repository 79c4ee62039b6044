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

std::vector<HarmonicSectionForcesResult> harmonic_section_forces(
    const RotorModel& model, const LinearRotorSystem& system,
    const std::vector<ComplexVector>& amplitudes, const std::vector<double>& frequencies,
    const std::vector<double>& spin_speeds) {
  if (frequencies.size() != amplitudes.size() || spin_speeds.size() != amplitudes.size())
    throw ModelError("section forces: one frequency and one spin speed per response are needed");
  for (const ComplexVector& q : amplitudes)
    if (q.size() != model.dof_count())
      throw ModelError(fmt::format("section forces: {} amplitudes for a model of {} DOFs", q.size(),
                                   model.dof_count()));
  // Each shaft element's matrices, formed once for every response: K, M, C without the
  // gyroscopic part, and G times its spool's ratio.
  struct ShaftMatrices {
    std::size_t element;
    std::vector<Index> dofs;
    Matrix k, m, c, g;
  };
  const DampingSpec& damping = model.damping();
  const auto* structural = std::get_if<StructuralDamping>(&damping);
  std::vector<ShaftMatrices> shafts;
  for (std::size_t k = 0; k < model.elements().size(); ++k) {
    const Element& e = *model.elements()[k];
    if (!is_shaft(e)) continue;
    ShaftMatrices s{k, element_dofs(e), e.stiffness(), e.mass(), e.damping(), Matrix()};
    if (const auto* r = std::get_if<RayleighDamping>(&damping))
      s.c += r->alpha * s.m + r->beta * s.k;
    if (system.damping_reference_frequency) {
      const double g =
          e.loss_factor() +
          (structural != nullptr && e.carries_structural_damping() ? structural->g : 0);
      s.c += (g / *system.damping_reference_frequency) * s.k;
    }
    const int spool = model.element_spool(k);
    s.g = spool != kNoSpool && e.spins()
              ? Matrix(model.spools()[static_cast<std::size_t>(spool)].speed_ratio * e.gyroscopic())
              : Matrix::Zero(e.local_size(), e.local_size());
    shafts.push_back(std::move(s));
  }
  std::vector<HarmonicSectionForcesResult> out(amplitudes.size());
  for (std::size_t j = 0; j < amplitudes.size(); ++j) {
    out[j].modal_damping_left_out = std::holds_alternative<ModalDamping>(damping);
    const double w = frequencies[j];
    for (const ShaftMatrices& s : shafts) {
      const Eigen::MatrixXcd dynamic =
          (s.k - w * w * s.m).cast<Complex>() + Complex(0.0, w) * (s.c + spin_speeds[j] * s.g);
      const ComplexVector f = dynamic * gather(amplitudes[j], s.dofs);
      out[j].elements.push_back(sections<HarmonicSectionResultant>(model, s.element, f));
    }
  }
  return out;
}

HarmonicSectionForcesResult harmonic_section_forces(const RotorModel& model,
                                                    const LinearRotorSystem& system,
                                                    const ComplexVector& amplitudes,
                                                    double frequency, double spin_speed) {
  return harmonic_section_forces(model, system, std::vector<ComplexVector>{amplitudes},
                                 std::vector<double>{frequency}, std::vector<double>{spin_speed})
      .front();
}

}  // namespace rubdyn
