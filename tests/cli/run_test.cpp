// `rubdyn run` and `rubdyn check` on study files, end to end.
#include <gtest/gtest.h>
#include <unistd.h>

#include "run_cli.hpp"

#include <sys/wait.h>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::pair<int, std::string> rubdyn(const std::string& arguments) {
  const auto r = rubdyn::test::run_rubdyn(arguments);
  return {r.status, r.output};
}

class RunCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("rubdyn-run-" +
           std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
           std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  // A short copy of the constant-speed example, with `extra` appended to [output].
  fs::path study(const std::string& output_extra = "") {
    const fs::path p = dir / "study.toml";
    std::ofstream(p)
        << "title = \"short run\"\n[model]\nfile = \"" << RUBDYN_EXAMPLES_DIR
        << "/reference_rotor/rotor.toml\"\n[damping]\nmodel = \"structural\"\ng = 0.02\n"
        << "[speed]\nprofile = \"constant\"\nrpm = 4000.0\n[[unbalance]]\nnode = 1\n"
        << "amount = 0.2\n[transient]\nduration = 0.02\ntime_step = 1e-5\n[output]\n"
        << "probes = [1, 3]\n"
        << output_extra;
    return p;
  }
  nlohmann::json summary() const {
    std::ifstream in(dir / "out" / "summary.json");
    return nlohmann::json::parse(in);
  }
  fs::path dir;
};

TEST_F(RunCommand, TitlesAndPathsAreDataNeverCommands) {
  // A title that would run commands if it reached gnuplot (or a shell) as script text, and an
  // output folder named with quotes, a backslash, $(…) and a space: the pictures are drawn, the
  // title is kept as given, and nothing runs.
  const fs::path mark = dir / "ran";
  const fs::path p = study();
  std::string text;
  {
    std::ifstream in(p);
    std::stringstream b;
    b << in.rdbuf();
    text = b.str();
  }
  const std::string title = "x\\nsystem(\\\"touch " + mark.string() + "-1\\\")\\n#' \\\\ $(touch " +
                            mark.string() + "-2) `touch " + mark.string() + "-3`";
  text.replace(text.find("\"short run\""), std::string("\"short run\"").size(),
               "\"" + title + "\"");
  std::ofstream(p) << text;
  const fs::path out = dir / "out $(touch ran-4) \\ \"q\" x";
  const auto [status, output] = rubdyn("run " + p.string() + " -q -o '" + out.string() + "'");
  ASSERT_EQ(status, 0) << output;
  for (const char* f : {"displacement.png", "orbit.png", "displacement.svg", "orbit.svg"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  for (int k = 1; k <= 3; ++k) EXPECT_FALSE(fs::exists(mark.string() + "-" + std::to_string(k)));
  EXPECT_FALSE(fs::exists(dir / "ran-4"));
  EXPECT_FALSE(fs::exists("ran-4"));
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_FALSE(s.contains("pictures_error")) << s.dump();
  EXPECT_NE(s["title"].get<std::string>().find("\nsystem("), std::string::npos);  // kept as given
}

TEST_F(RunCommand, WritesEveryOutputAndASummary) {
  const auto [status, output] = rubdyn("run " + study().string() + " -o " + (dir / "out").string());
  ASSERT_EQ(status, 0) << output;
  for (const char* f : {"summary.json", "probes.csv", "supports.csv", "transient.h5",
                        "displacement.png", "displacement.svg", "orbit.png", "orbit.svg"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  const nlohmann::json s = summary();
  EXPECT_EQ(s["status"], "completed");
  EXPECT_EQ(s["steps"], 2000);
  EXPECT_EQ(s["probes"].size(), 2u);
  EXPECT_GT(s["probes"][0]["max_radial_displacement"].get<double>(), 0.0);
  EXPECT_EQ(s["units"]["length"], "in");
  // Every CSV column ends in its unit.
  std::ifstream probes(dir / "out" / "probes.csv");
  std::string header;
  std::getline(probes, header);
  EXPECT_EQ(header.substr(0, header.find(",node3")),
            "time_s,speed_rpm,node1_ux_in,node1_uy_in,node1_uz_in,node1_rx_rad,node1_ry_rad,"
            "node1_rz_rad,node1_radial_in");
  std::ifstream supports(dir / "out" / "supports.csv");
  std::getline(supports, header);
  EXPECT_EQ(header,
            "time_s,clamp_fx_lbf,clamp_fy_lbf,clamp_fz_lbf,clamp_mx_lbf*in,clamp_my_lbf*in,"
            "clamp_mz_lbf*in");
  ASSERT_EQ(s["supports"].size(), 1u);
  // The clamp by its [[support]] name, with each peak of its load and when it occurs.
  const nlohmann::json& clamp = s["supports"][0];
  EXPECT_EQ(clamp["name"], "clamp");
  EXPECT_EQ(clamp["node"], 6);
  for (const char* peak : {"radial_force", "bending_moment"}) {
    EXPECT_GT(clamp[std::string("max_") + peak].get<double>(), 0.0) << peak;
    const double t = clamp[std::string("time_of_max_") + peak + "_s"];
    EXPECT_GT(t, 0.0) << peak;
    EXPECT_LE(t, s["final_time_s"].get<double>()) << peak;
  }
  EXPECT_GE(clamp["max_axial_force"].get<double>(), 0.0);
  EXPECT_GE(clamp["max_torque"].get<double>(), 0.0);
  EXPECT_EQ(s["units"]["moment"], "lbf*in");
  // HDF5 files start with the signature \x89HDF.
  std::ifstream h5(dir / "out" / "transient.h5", std::ios::binary);
  char sig[4] = {};
  h5.read(sig, 4);
  EXPECT_EQ(std::string(sig + 1, 3), "HDF");
}

TEST_F(RunCommand, ATwoSpoolBladeOutSlowsTheFanSpoolAndHoldsTheCoreSpool) {
  // The committed two-spool blade-out, whole (0.5 s, about 1 s of run): the LP speed follows
  // from its torques, the rub on the fan casing the largest of them; the HP spool is held at
  // 9000 rpm; the energy budget closes.
  const fs::path study = fs::path(RUBDYN_EXAMPLES_DIR) / "two_spool" / "two_spool_blade_out.toml";
  const auto [status, output] = rubdyn("run " + study.string() + " -o " + (dir / "out").string());
  ASSERT_EQ(status, 0) << output;
  EXPECT_NE(output.find("spool \"HP\": held at 9000 rpm"), std::string::npos) << output;
  const nlohmann::json sum = summary();
  const nlohmann::json& spin = sum["spin"];
  EXPECT_LT(spin["final_speed_rpm"].get<double>(), 0.5 * 5000.0);
  const nlohmann::json& work = spin["torque_work"];
  for (const char* other : {"drag", "unbalance", "versus_speed"})
    EXPECT_GT(-work["interactions"].get<double>(), 5 * std::abs(work[other].get<double>()))
        << other;
  // The budget: 1e-12 of the spin energy lost (measured 1.6e-13).
  EXPECT_LT(spin["energy_budget_largest_residual"].get<double>(),
            1e-12 * std::abs(spin["kinetic_energy_change"].get<double>()));
  for (const char* f : {"spin.png", "displacement.png", "orbit.png", "energy.csv"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  // How each spool turned: LP from 5000 rpm to the final free speed, HP held at 9000 rpm.
  const nlohmann::json& spools = sum["spools"];
  ASSERT_EQ(spools.size(), 2u);
  EXPECT_EQ(spools[0]["name"], "LP");
  EXPECT_EQ(spools[0]["held"], false);
  EXPECT_DOUBLE_EQ(spools[0]["final_speed_rpm"].get<double>(),
                   spin["final_speed_rpm"].get<double>());
  EXPECT_EQ(spools[1]["name"], "HP");
  EXPECT_EQ(spools[1]["held"], true);
  EXPECT_DOUBLE_EQ(spools[1]["initial_speed_rpm"].get<double>(), 9000.0);
  EXPECT_DOUBLE_EQ(spools[1]["final_speed_rpm"].get<double>(), 9000.0);
}

TEST_F(RunCommand, TheEngineSystemBladeOutLoadsTheMountsAndWritesThemAsBulkData) {
  // The committed engine-system blade-out (0.3 s, about 1 s of run): the fan rubs the flexible
  // casing's centre node; the loads go through the spokes, ring and struts into the mounts, and
  // interface_loads.bdf holds the three mounts' and the rub's loads for the airframe.
  const fs::path study = fs::path(RUBDYN_EXAMPLES_DIR) / "engine_system" / "blade_out.toml";
  const auto [status, output] = rubdyn("run " + study.string() + " -o " + (dir / "out").string());
  ASSERT_EQ(status, 0) << output;
  const nlohmann::json sum = summary();
  EXPECT_EQ(sum["status"], "completed");
  std::map<std::string, double> peak;
  for (const nlohmann::json& s : sum["supports"])
    peak[s["name"].get<std::string>()] = s["max_radial_force"].get<double>();
  // The casing's mounts carry load only through the casing: the rub's and the frame's.
  for (const char* mount : {"left_mount", "right_mount", "rear_mount"}) EXPECT_GT(peak[mount], 1e3);
  // The casing (node 100) moves.
  for (const nlohmann::json& p : sum["probes"])
    if (p["node"] == 100) {
      EXPECT_GT(p["max_radial_displacement"].get<double>(), 0.01);
    }
  const std::string bulk = read_text(dir / "out" / "interface_loads.bdf");
  EXPECT_NE(bulk.find("DLOAD,1000,1.0,1.0,1001"), std::string::npos);
  for (const char* grid : {"$ left_mount: at grid 201", "$ right_mount: at grid 205",
                           "$ rear_mount: at grid 216", "$ fan_rub: at grid 100"})
    EXPECT_NE(bulk.find(grid), std::string::npos) << grid;
  for (const char* f : {"supports.png", "supports.svg", "contact.png"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
}

TEST_F(RunCommand, TheFusedBearingExampleFailsItsFuseAndRunsOnThroughIt) {
  // examples/engine_physics/: a blade-out whose front bearing fails at 6e4 lbf, beside a
  // squeeze-film damper, with a Hertz-like rub on a sprung casing.
  const fs::path study = fs::path(RUBDYN_EXAMPLES_DIR) / "engine_physics" / "blade_out.toml";
  const auto [status, output] = rubdyn("run " + study.string() + " -o " + (dir / "out").string());
  ASSERT_EQ(status, 0) << output;
  EXPECT_NE(output.find("support \"front_bearing\" fuse failed"), std::string::npos) << output;
  const nlohmann::json sum = summary();
  EXPECT_EQ(sum["status"], "completed");
  ASSERT_EQ(sum["events"].size(), 1u);
  const double failed = sum["events"][0]["time_s"].get<double>();
  EXPECT_GT(failed, 0.0);
  EXPECT_LT(failed, 0.01);  // within the first turn of the whirl's build-up
  std::map<std::string, double> peak;
  for (const nlohmann::json& s : sum["supports"])
    peak[s["name"].get<std::string>()] = s["max_radial_force"].get<double>();
  // The fuse took at most its load plus one step's growth; the rear bearing took over.
  EXPECT_GE(peak["front_bearing"], 6e4);
  EXPECT_LT(peak["front_bearing"], 6.2e4);
  EXPECT_GT(peak["rear_bearing"], peak["front_bearing"] / 2);
  for (const char* f : {"supports.png", "orbit.png", "contact.png"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
}

TEST_F(RunCommand, TheWearingCasingExampleWearsItsStripWhereTheMountsStiffenTheRing) {
  // examples/wearing_casing/: a blade-out whose flexible fan blades rub a casing ring of 64 beams
  // on four mounts through an abradable strip worn by Archard's law, with a fused front bearing.
  const fs::path study = fs::path(RUBDYN_EXAMPLES_DIR) / "wearing_casing" / "blade_out.toml";
  const auto [status, output] = rubdyn("run " + study.string() + " -o " + (dir / "out").string());
  ASSERT_EQ(status, 0) << output;
  EXPECT_NE(output.find("support \"front_bearing\" fuse failed"), std::string::npos) << output;
  const nlohmann::json sum = summary();
  EXPECT_EQ(sum["status"], "completed");
  const nlohmann::json& rub = sum["interactions"][0];
  const double worn = rub["max_worn_depth"].get<double>();
  EXPECT_GT(worn, 0.0);
  EXPECT_LT(worn, 0.1);  // not worn through the 0.1-in strip
  EXPECT_GT(rub["wear_work"].get<double>(), 0.0);
  EXPECT_LT(rub["wear_work"].get<double>(), rub["rub_work"].get<double>());
  // The last row of wear.csv: the ring is stiffest at its mounts (0°, 90°, 180°, 270°), where
  // the tips wear deepest; midway between them it gives way and wears less.
  std::ifstream csv(dir / "out" / "wear.csv");
  std::string line, last;
  std::getline(csv, line);
  EXPECT_NE(line.find("fan_rub_depth_at_90deg_in"), std::string::npos) << line.substr(0, 200);
  while (std::getline(csv, line))
    if (!line.empty()) last = line;
  std::vector<double> row;
  std::stringstream cells(last);
  for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
  ASSERT_EQ(row.size(), 1u + 64 + 1);
  const auto depth = [&](int sector) { return row[1 + static_cast<std::size_t>(sector)]; };
  for (int mount : {0, 16, 32, 48}) EXPECT_GT(depth(mount), depth(mount + 8)) << mount;
  for (const char* f : {"wear.png", "orbit.png", "supports.png", "blades.png", "blades.csv"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  // The blades bend under the rub and the whirl, by a fraction of the 0.1-in clearance's order
  // (measured 0.21 in at most, on a 6-in blade).
  const double bent = rub["max_blade_deflection"].get<double>();
  EXPECT_GT(bent, 0.01);
  EXPECT_LT(bent, 1.0);
}

TEST_F(RunCommand, AFreeSpinWritesItsSpeedTorquesAndWork) {
  // The free-spin example shortened: the speed from the rub, windmilling and drag torques.
  const fs::path p = dir / "free.toml";
  std::ifstream example(fs::path(RUBDYN_EXAMPLES_DIR) / "blade_out" / "free_spin_6000rpm.toml");
  std::stringstream text;
  text << example.rdbuf();
  std::string s = text.str();
  const auto replace = [&s](const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
  };
  replace("../reference_rotor/", std::string(RUBDYN_EXAMPLES_DIR) + "/reference_rotor/");
  replace("duration = 2.0", "duration = 0.05");
  std::ofstream(p) << s;
  const auto [status, output] = rubdyn("run " + p.string() + " -o " + (dir / "out").string());
  ASSERT_EQ(status, 0) << output;
  EXPECT_NE(output.find("free speed from 6000 rpm at t = 0"), std::string::npos) << output;
  for (const char* f : {"spin.csv", "energy.csv", "spin.png", "spin.svg", "transient.h5"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  std::ifstream csv(dir / "out" / "spin.csv");
  std::string header, first, line, last;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "time_s,speed_rpm,speed_rad_s,angle_rad,acceleration_rad_s2,"
            "torque_interactions_lbf*in,torque_unbalance_lbf*in,torque_drag_lbf*in,"
            "torque_versus_speed_lbf*in,torque_versus_time_lbf*in,torque_total_lbf*in,"
            "work_interactions_lbf*in,work_unbalance_lbf*in,work_drag_lbf*in,"
            "work_versus_speed_lbf*in,work_versus_time_lbf*in,work_total_lbf*in,"
            "kinetic_energy_lbf*in");
  std::getline(csv, first);
  while (std::getline(csv, line)) last = line;
  EXPECT_EQ(first.substr(0, first.find(',', first.find(',') + 1)), "0,6000");
  const nlohmann::json sum = summary();
  const nlohmann::json& spin = sum["spin"];
  // J: the disk's 16 and the shaft's rho (pi/32)(OD^4 - ID^4) L = 1.931 lbf*s^2*in, with
  // rho = 0.283 lbm/in^3 / g_c (g_c = 9.80665 m/s^2 in in/s^2).
  const double shaft = 0.283 / (9.80665 / 0.0254) * 3.14159265358979 / 32 * (1296.0 - 625.0) * 40.0;
  EXPECT_NEAR(spin["polar_inertia"].get<double>(), 16.0 + shaft, 1e-9 * 18.0);
  EXPECT_LT(spin["final_speed_rpm"].get<double>(), 6000.0);
  EXPECT_DOUBLE_EQ(sum["final_speed_rpm"].get<double>(), spin["final_speed_rpm"].get<double>());
  // The drag and the windmilling torque above its 1500 rpm slow the rotor; the energy closes.
  EXPECT_LT(spin["torque_work"]["drag"].get<double>(), 0.0);
  EXPECT_LT(spin["torque_work"]["versus_speed"].get<double>(), 0.0);
  const double change = spin["kinetic_energy_change"];
  EXPECT_NEAR(change, spin["torque_work"]["total"].get<double>(), 1e-9 * std::abs(change));
  // The whole budget, vibration and spin, closes for the example's average acceleration.
  EXPECT_LT(spin["energy_budget_largest_residual"].get<double>(), 1e-9 * std::abs(change));
}

TEST_F(RunCommand, AContactClosedAtTheStartIsWarnedAbout) {
  // The disk starts 0.05 in off centre in a 0.01 in radial gap: 0.04 in inside the casing.
  const fs::path p = study(
      "\n[[interaction]]\ntype = \"radial_gap\"\nname = \"casing\"\nnode = 1\n"
      "clearance = 0.01\nstiffness = 1e5\n[[initial_state]]\nnode = 1\ndof = \"ux\"\nq = 0.05\n");
  std::string text;
  {
    std::ifstream in(p);
    std::stringstream b;
    b << in.rdbuf();
    text = b.str();
  }
  text.replace(text.find("[transient]\n"), 12, "[transient]\ninitial = \"given\"\n");
  std::ofstream(p) << text;
  const auto [status, output] = rubdyn("run " + p.string() + " -q -o " + (dir / "out").string());
  ASSERT_EQ(status, 0) << output;
  EXPECT_NE(output.find("warning: interaction \"casing\" (radial_gap) is in contact at t = 0 with "
                        "a penetration of 0.04 in"),
            std::string::npos)
      << output;
  const nlohmann::json s = summary();
  ASSERT_EQ(s["warnings"].size(), 1u);
  EXPECT_NE(s["warnings"][0].get<std::string>().find("inside its clearance"), std::string::npos);
}

TEST_F(RunCommand, DivergenceStopsWithADiagnosisAndKeepsWhatWasComputed) {
  const auto [status, output] = rubdyn("run " + study("displacement_limit = 0.05\n").string() +
                                       " -q -o " + (dir / "out").string());
  EXPECT_EQ(status, 4) << output;
  const nlohmann::json s = summary();
  EXPECT_EQ(s["status"], "diverged");
  const std::string message = s["message"];
  EXPECT_NE(message.find("beyond the limit"), std::string::npos) << message;
  EXPECT_NE(message.find("node 1"), std::string::npos) << message;
  EXPECT_LT(s["final_time_s"].get<double>(), 0.02);
  EXPECT_GT(s["recorded_times"].get<int>(), 1);
  EXPECT_TRUE(fs::exists(dir / "out" / "probes.csv"));
}

TEST_F(RunCommand, InterruptKeepsWhatWasComputed) {
  // 20 s at h = 1e-6 s would take ~10 s; SIGINT after 1 s must stop it cleanly (exit 130) and
  // write the outputs with status "interrupted".
  fs::path p = study("every = 10000\n");
  std::string text;
  {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    text = s.str();
  }
  text.replace(text.find("duration = 0.02\ntime_step = 1e-5"), 32,
               "duration = 20.0\ntime_step = 1e-6");
  std::ofstream(p) << text;
  const auto [status, output] = rubdyn("run " + p.string() + " -q -o " + (dir / "out").string() +
                                       " & pid=$!; sleep 1; kill -INT $pid; wait $pid");
  EXPECT_EQ(status, 130) << output;
  const nlohmann::json s = summary();
  EXPECT_EQ(s["status"], "interrupted");
  EXPECT_GT(s["final_time_s"].get<double>(), 0.0);
  EXPECT_LT(s["final_time_s"].get<double>(), 20.0);
  EXPECT_TRUE(fs::exists(dir / "out" / "transient.h5"));
}

TEST_F(RunCommand, CheckValidatesAStudy) {
  const auto [status, output] = rubdyn("check " + study().string());
  EXPECT_EQ(status, 0) << output;
  EXPECT_NE(output.find("valid study"), std::string::npos) << output;
}

TEST_F(RunCommand, BadStudyNamesFileLineAndKey) {
  const fs::path p = study("colour = \"red\"\n");
  const auto [status, output] = rubdyn("check " + p.string());
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find(p.string() + ":18:"), std::string::npos) << output;
  EXPECT_NE(output.find("'output.colour': unknown key"), std::string::npos) << output;
}

TEST_F(RunCommand, ATransientDeckRunsAsItsOwnStudy) {
  // MSC's V12902 (SOL 129, a CGAP impact, two subcases) run from the deck alone: its units are
  // stated, its steps, initial velocities and gap come from the deck.
  const std::string deck =
      std::string(RUBDYN_TEST_DATA_DIR) + "/nastran/msc_v12902_gap_impact/v12902.bdf";
  const auto [status, output] =
      rubdyn("run " + deck + " --units SI --no-pictures -o " + (dir / "out").string());
  ASSERT_EQ(status, 0) << output;
  EXPECT_NE(output.find("SOL 129 runs as rubdyn's direct transient"), std::string::npos) << output;
  EXPECT_NE(output.find("step 0.025 s, 200 steps nominal"), std::string::npos) << output;
  const nlohmann::json sum = summary();
  EXPECT_EQ(sum["status"], "completed");
  EXPECT_NE(read_text(dir / "out" / "interactions.csv").find("cgap_899_fx_N"), std::string::npos);
  // Without --units, and a deck of another SOL, are refused with what to do.
  EXPECT_NE(rubdyn("run " + deck).second.find("--units SI or --units in-lbf-s"), std::string::npos);
  const std::string modes =
      std::string(RUBDYN_TEST_DATA_DIR) + "/nastran/cofe_svanberg_cantilever/cbar/modes.dat";
  const auto [refused, why] = rubdyn("run " + modes + " --units SI");
  EXPECT_EQ(refused, 1);
  EXPECT_NE(why.find("is not a transient: `rubdyn modes"), std::string::npos) << why;
}

}  // namespace
