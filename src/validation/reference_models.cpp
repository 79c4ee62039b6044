#include "rubdyn/validation/reference_models.hpp"

#include <fstream>
#include <stdexcept>

#include "rubdyn/core/units.hpp"
#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/elements/timoshenko_shaft.hpp"

namespace rubdyn::validation {

nlohmann::json load_reference_case(const std::filesystem::path& dir, const std::string& file_name) {
  const std::filesystem::path path = dir / file_name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  return nlohmann::json::parse(in);
}

RotorModel friswell_rotor(const nlohmann::json& ref, int per) {
  const auto& mat = ref.at("material");
  Material steel{"steel", mat.at("E_Pa").get<double>(), mat.at("G_Pa").get<double>(),
                 mat.at("rho_kg_m3").get<double>()};
  const auto& model = ref.at("model");
  std::vector<Node> nodes;
  std::vector<std::shared_ptr<const Element>> elements;
  double z = 0;
  nodes.push_back({0, z});
  for (const auto& e : model.at("shaft_elements")) {
    const double l = e.at("L_m").get<double>() / per;
    const ShaftSection s{e.at("od_m").get<double>(), e.at("id_m").get<double>()};
    for (int k = 0; k < per; ++k) {
      z += l;
      const auto a = static_cast<Index>(nodes.size() - 1);
      nodes.push_back({static_cast<int>(nodes.size()), z});
      elements.push_back(std::make_shared<TimoshenkoShaft>(
          a, a + 1, l, s, steel, cowper_shear_coefficient(s, steel.poisson_ratio())));
    }
  }
  for (const auto& d : model.at("disks")) {
    const auto node = static_cast<Index>(d.at("node").get<int>() * per);
    elements.push_back(std::make_shared<RigidDisk>(
        node, DiskProperties{d.at("m_kg").get<double>(), d.at("Ip_kg_m2").get<double>(),
                             d.at("Id_kg_m2").get<double>()}));
  }
  for (const auto& b : model.at("bearings")) {
    SupportCoefficients c;
    c.stiffness(0, 0) = b.at("kxx").get<double>();
    c.stiffness(1, 1) = b.at("kyy").get<double>();
    c.damping(0, 0) = b.value("cxx", 0.0);
    c.damping(1, 1) = b.value("cyy", 0.0);
    elements.push_back(
        std::make_shared<SpringDamper>(static_cast<Index>(b.at("node").get<int>() * per), c));
  }
  return RotorModel(ref.at("id").get<std::string>(), UnitSystem::SI, std::move(nodes),
                    std::move(elements), NoDamping{});
}

RotorModel disk_on_springs(double m, double ip, double id, double k, double c, double kr) {
  SupportCoefficients s;
  s.stiffness(0, 0) = s.stiffness(1, 1) = s.stiffness(2, 2) = k;
  s.damping(0, 0) = s.damping(1, 1) = c;
  s.stiffness(3, 3) = s.stiffness(4, 4) = s.stiffness(5, 5) = kr;
  std::vector<std::shared_ptr<const Element>> e = {
      std::make_shared<RigidDisk>(0, DiskProperties{m, ip, id}),
      std::make_shared<SpringDamper>(0, s)};
  return RotorModel("disk on springs", UnitSystem::SI, {{1, 0.0}}, e, NoDamping{});
}

RotorModel refined_reference_rotor(int elements) {
  const Material steel{"steel", 30e6, 30e6 / 2.6, 0.283 / kGcInPerS2};
  const ShaftSection section{6.0, 5.0};
  const double kappa = cowper_shear_coefficient(section, steel.poisson_ratio());
  std::vector<Node> nodes;
  std::vector<std::shared_ptr<const Element>> e;
  for (int i = 0; i <= elements; ++i) nodes.push_back({i + 1, 40.0 * (elements - i) / elements});
  for (int i = 0; i < elements; ++i)
    e.push_back(
        std::make_shared<TimoshenkoShaft>(i + 1, i, 40.0 / elements, section, steel, kappa));
  e.push_back(std::make_shared<RigidDisk>(0, DiskProperties{0.4, 16.0, 8.0}));
  SupportCoefficients clamp;
  for (int d = 0; d < 6; ++d) clamp.stiffness(d, d) = d < 3 ? 1e10 : 1e12;
  e.push_back(std::make_shared<SpringDamper>(elements, clamp));
  return RotorModel("refined reference rotor", UnitSystem::InLbfS, nodes, e,
                    StructuralDamping{0.02, std::nullopt});
}

}  // namespace rubdyn::validation
