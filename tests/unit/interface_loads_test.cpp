// The interface loads of a transient as NASTRAN bulk data, read back by the bulk-data reader:
// one DAREA, TLOAD1 and TABLED1 per nonzero component, on the grid the structure receives the
// load at, with the history to 9 significant digits, summed by one DLOAD.
#include <gtest/gtest.h>

#include <map>

#include "io/detail/bulk_data.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/io/interface_loads.hpp"
#include "rubdyn/io/model_reader.hpp"

namespace rubdyn {
namespace {

const char* kModel = R"(name = "mounted"
[units]
system = "SI"
[[material]]
name = "steel"
E = 2.1e11
nu = 0.3
rho = 7800.0
[[node]]
id = 1
z = 0.0
[[node]]
id = 2
z = 0.5
[[node]]
id = 7
z = 0.5
x = 0.2
[[shaft]]
nodes = [1, 2]
material = "steel"
outer_diameter = 0.05
[[beam]]
nodes = [2, 7]
material = "steel"
orientation = [0.0, 0.0, 1.0]
outer_diameter = 0.05
[[support]]
name = "mount"
node = 7
kxx = 1e8
kyy = 1e8
[[support]]
name = "bearing"
nodes = [1, 7]
kxx = 1e8
kyy = 1e8
[damping]
model = "none"
)";

TEST(InterfaceLoads, ReadBackTheyAreTheHistoriesOnTheStructuresGrids) {
  Study study;
  study.title = "test";
  study.model = std::make_shared<RotorModel>(read_model_string(kModel, "m.toml"));
  study.interface_loads = {"bearing", "rub", "mount"};
  study.interface_loads_first_id = 5000;
  InteractionSpec rub;
  rub.name = "rub";
  rub.node = 2;
  rub.case_node = 7;
  study.interactions = {rub};
  TransientResult r;
  r.time = {0.0, 0.001, 0.002};
  SupportLoadHistory mount{"mount", 2, Matrix::Zero(3, 6)};
  mount.load.col(1) << 0.0, -123.456789012, 1e-7;  // fy only
  SupportLoadHistory bearing{"bearing", 0, Matrix::Zero(3, 6)};
  bearing.load.col(0) << 1.0, 2.0, 3.0;
  r.supports = {mount, bearing};
  InteractionHistory contact;
  contact.name = "rub";
  contact.node = 1;
  contact.load = Matrix::Zero(3, 6);
  contact.load.col(5) << 0.0, 10.0, 20.0;  // a torque on the rotor: its reaction on the casing
  r.interactions = {contact};

  const std::string text = interface_loads_bulk(study, r);
  const bulk::Deck deck = bulk::read_deck_string(text, "loads.bdf", ".");
  std::map<int, std::pair<int, int>> darea;  // id -> (grid, component)
  std::map<int, std::vector<double>> tables;
  std::vector<int> dload;
  for (const bulk::Card& c : deck.cards) {
    if (c.name() == "DAREA") {
      darea[c.integer(1, "SID")] = {c.integer(2, "P"), c.integer(3, "C")};
      EXPECT_EQ(c.real(4, "A"), 1.0);
    } else if (c.name() == "TLOAD1") {
      EXPECT_EQ(c.integer(2, "EXCITEID"), c.integer(1, "SID"));
      EXPECT_EQ(c.integer(4, "TYPE"), 0);
      EXPECT_EQ(c.integer(5, "TID"), c.integer(1, "SID"));
    } else if (c.name() == "TABLED1") {
      std::vector<double> v;
      for (std::size_t f = 9; c.text(f) != "ENDT"; ++f) v.push_back(c.real(f, "xy"));
      tables[c.integer(1, "TID")] = v;
      EXPECT_EQ(c.text(2), "LINEAR");
    } else if (c.name() == "DLOAD") {
      EXPECT_EQ(c.integer(1, "SID"), 5000);
      for (std::size_t f = 3; f + 1 <= c.size() && !c.blank(f); f += 2) {
        EXPECT_EQ(c.real(f, "S"), 1.0);
        dload.push_back(c.integer(f + 1, "L"));
      }
    } else {
      ADD_FAILURE() << "unexpected card " << c.name();
    }
  }
  // bearing (k = 0): fx on its second node 7; rub (k = 1): −mz on the case node 7; mount
  // (k = 2): fy on its own node 7 (grounded).
  const std::map<int, std::pair<int, int>> want = {{5001, {7, 1}}, {5016, {7, 6}}, {5022, {7, 2}}};
  EXPECT_EQ(darea, want);
  EXPECT_EQ(dload, (std::vector<int>{5001, 5016, 5022}));
  const auto expect_table = [&](int id, const std::vector<double>& values) {
    const std::vector<double>& t = tables.at(id);
    ASSERT_EQ(t.size(), 2 * values.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
      EXPECT_EQ(t[2 * i], r.time[i]);
      EXPECT_NEAR(t[2 * i + 1], values[i], 5e-9 * std::abs(values[i]));  // 9 digits
    }
  };
  expect_table(5001, {1.0, 2.0, 3.0});
  expect_table(5016, {0.0, -10.0, -20.0});
  expect_table(5022, {0.0, -123.456789012, 1e-7});

  study.interface_loads = {"nothing"};
  EXPECT_THROW(interface_loads_bulk(study, r), ModelError);
}

}  // namespace
}  // namespace rubdyn
