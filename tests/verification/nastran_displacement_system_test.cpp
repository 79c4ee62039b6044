// GRID CD: a grid's components in its own rectangular displacement system. A spring, a DMIG
// entry, a DAREA, a CBAR orientation and an SPC given on such components act along that
// system's axes, checked against the closed form of a mass on three skew springs and against
// the same decks written in the basic system.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/analysis/modal_analysis.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/io/nastran_import.hpp"
#include "rubdyn/model/assembly.hpp"

namespace rubdyn {
namespace {

// System 5: turned 30° about basic z, then tilted 20° about its own x. Its axes, as rows.
Eigen::Matrix3d system5() {
  const double a = 30 * std::numbers::pi / 180, b = 20 * std::numbers::pi / 180;
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d rx = Eigen::AngleAxisd(b, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return (rz * rx).transpose();  // rows: the system's x, y, z in the basic one
}

// CORD2R 5 through its origin, a point on its z axis and one in its x-z plane.
std::string cord2r_5() {
  const Eigen::Matrix3d a = system5();
  const Eigen::Vector3d z = a.row(2), x = a.row(0);
  return fmt::format("CORD2R,5,,0.,0.,0.,{:#.17g},{:#.17g},{:#.17g}\n,{:#.17g},{:#.17g},{:#.17g}\n",
                     z.x(), z.y(), z.z(), x.x(), x.y(), x.z());
}

// A 2-kg CONM2 at grid 1 (CD 5) on grounded springs 1e5, 4e5, 9e5 along its system's 1, 2, 3,
// its rotations held (SPC 456: any system's). `stiffness` gives the springs' cards.
std::string mass_on_springs(const std::string& stiffness, const std::string& cases = "") {
  return "SOL 103\nCEND\nSPC = 1\n" + cases + "BEGIN BULK\nGRID,1,,0.,0.,0.,5\n" + cord2r_5() +
         "CONM2,10,1,,2.\nSPC1,1,456,1\n" + stiffness + "ENDDATA\n";
}

const std::string kSprings = "CELAS2,21,1.+5,1,1\nCELAS2,22,4.+5,1,2\nCELAS2,23,9.+5,1,3\n";

std::vector<Mode> modes(const RotorModel& m) {
  ModalOptions o;
  o.count = 3;
  return ModalSolver(build_linear_system(m), o).solve(0.0).modes;
}

// Closed form: ω_i = √(k_i / m), each mode along the system's axis i (to round-off).
TEST(GridDisplacementSystem, SkewSpringsVibrateAlongTheSystemsAxes) {
  const NastranImport deck =
      import_nastran_string(mass_on_springs(kSprings), "cd.bdf", UnitSystem::SI);
  const std::vector<Mode> m = modes(deck.model);
  ASSERT_EQ(m.size(), 3u);
  const Eigen::Matrix3d axes = system5();
  const double k[] = {1e5, 4e5, 9e5};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(m[static_cast<std::size_t>(i)].natural_frequency, std::sqrt(k[i] / 2.0),
                1e-10 * std::sqrt(k[i] / 2.0));
    const Eigen::Vector3d u = m[static_cast<std::size_t>(i)].shape.head<3>().real();
    EXPECT_NEAR(std::abs(u.normalized().dot(axes.row(i).transpose())), 1.0, 1e-12) << i;
  }
  // The same springs as one DMIG on the system's components: the same stiffness.
  const NastranImport dmig = import_nastran_string(
      mass_on_springs("DMIG,KS,0,6,1,0\nDMIG,KS,1,1,,1,1,1.+5\nDMIG,KS,1,2,,1,2,4.+5\n"
                      "DMIG,KS,1,3,,1,3,9.+5\n",
                      "K2GG = KS\n"),
      "cd_dmig.bdf", UnitSystem::SI);
  const SparseMatrix ks = assemble(deck.model).stiffness, kd = assemble(dmig.model).stiffness;
  EXPECT_LE(SparseMatrix(ks - kd).norm(), 1e-12 * ks.norm());
}

// A DAREA and TICs on the system's components; a component along a basic axis is a DOF.
TEST(GridDisplacementSystem, LoadsAndHeldComponentsFollowTheSystem) {
  const NastranImport deck = import_nastran_string(
      mass_on_springs(kSprings + "TLOAD2,7,8,,,0.,1.,10.\nDAREA,8,1,2,50.\n", "DLOAD = 7\n"),
      "cd_load.bdf", UnitSystem::SI);
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const DeckDynamicLoad& l : deck.dynamic_loads) f[l.dof] += l.amplitude;
  EXPECT_LE((f - 50.0 * system5().row(1).transpose()).norm(), 1e-12 * 50);
  // A TIC on the system's components: the velocity V0 along its axis 2, the displacement U0
  // along its axis 3 (the components it leaves out start at 0).
  const NastranImport started = import_nastran_string(
      mass_on_springs(kSprings + "TIC,9,1,2,,3.\nTIC,9,1,3,.5\n"), "cd_tic.bdf", UnitSystem::SI);
  Eigen::Vector3d u0 = Eigen::Vector3d::Zero(), v0 = Eigen::Vector3d::Zero();
  for (const DeckInitialValue& v : started.initial_sets.at(9)) {
    u0[v.dof] += v.displacement;
    v0[v.dof] += v.velocity;
  }
  EXPECT_LE((v0 - 3.0 * system5().row(1).transpose()).norm(), 1e-12 * 3);
  EXPECT_LE((u0 - 0.5 * system5().row(2).transpose()).norm(), 1e-12);

  // System 6: its x is basic y, its y basic −x. Holding its component 1 holds uy; its 2, ux.
  const std::string cord6 = "CORD2R,6,,0.,0.,0.,0.,0.,1.\n,0.,1.,0.\n";
  const auto fixed = [&](const std::string& spc) {
    const NastranImport d = import_nastran_string(
        "SOL 103\nCEND\nSPC = 1\nBEGIN BULK\nGRID,1,,0.,0.,0.,6\n" + cord6 +
            "CONM2,10,1,,2.\n,1.,,1.,,,1.\nCELAS2,21,1.+5,1,1\nCELAS2,22,1.+5,1,2\n"
            "CELAS2,23,1.+5,1,3\nSPC1,1,456,1\n" +
            spc + "ENDDATA\n",
        "cd6.bdf", UnitSystem::SI);
    return d.model.fixed_dofs();
  };
  EXPECT_EQ(fixed("SPC1,1,1,1\n"), (std::vector<Index>{1, 3, 4, 5}));
  EXPECT_EQ(fixed("SPC1,1,2,1\n"), (std::vector<Index>{0, 3, 4, 5}));
}

// A CBAR's orientation vector and offsets are in its grids' displacement systems: a cantilever
// whose root grid's system turns the vector gives the basic deck's frequencies.
TEST(GridDisplacementSystem, ABarsOrientationIsInItsFirstGridsSystem) {
  const auto cantilever = [](const std::string& grid1, const std::string& v) {
    return "SOL 103\nCEND\nSPC = 1\nBEGIN BULK\n" + grid1 +
           "GRID,2,,1.,0.,0.\nGRID,3,,2.,0.,0.\nCORD2R,6,,0.,0.,0.,0.,0.,1.\n,0.,1.,0.\n"
           "CBAR,11,5,1,2," +
           v +
           "\nCBAR,12,5,2,3,0.,0.,1.\n"
           "PBAR,5,7,2.-3,4.-7,1.-7,5.-7\nMAT1,7,2.1+11,,.3,7800.\nSPC1,1,123456,1\nENDDATA\n";
  };
  // CD 6's y is basic −x, its x basic y: v = (0, 0, 1) basic is (0, 0, 1) in system 6 too, and
  // basic (0, 1, 0) is its (1, 0, 0).
  const RotorModel basic =
      import_nastran_string(cantilever("GRID,1,,0.,0.,0.\n", "0.,1.,0."), "a.bdf", UnitSystem::SI)
          .model;
  const RotorModel turned =
      import_nastran_string(cantilever("GRID,1,,0.,0.,0.,6\n", "1.,0.,0."), "b.bdf", UnitSystem::SI)
          .model;
  const SparseMatrix a = assemble(basic).stiffness, b = assemble(turned).stiffness;
  EXPECT_LE(SparseMatrix(a - b).norm(), 1e-12 * a.norm());
}

std::string error(const std::string& text) {
  try {
    import_nastran_string(text, "bad.bdf", UnitSystem::SI);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// Systems 8 (cylindrical) and 9 (spherical): origin (1, 0, 2), z along (0, 1, 1)/√2, x in the
// plane with (1, 0, 0).
const std::string kCurvedSystems =
    "CORD2C,8,,1.,0.,2.,1.,1.,3.\n,2.,0.,2.\nCORD2S,9,,1.,0.,2.,1.,1.,3.\n,2.,0.,2.\n";

// The directions of system 8 (cylindrical: e_R, e_θ, e_z) or 9 (spherical: e_R, e_θ, e_φ) at p,
// as rows, found independently of the importer's angles by projection: e_R the offset from the
// axis (from the origin, spherical), e_z the axis, e_θ = e_z × e_R (cylindrical); e_φ = e_z × e_R
// normalised and e_θ = e_φ × e_R (spherical).
Eigen::Matrix3d curved_directions(bool cylindrical, const Eigen::Vector3d& p) {
  const Eigen::Vector3d origin(1, 0, 2), ez = Eigen::Vector3d(0, 1, 1).normalized();
  Eigen::Matrix3d e;
  if (cylindrical) {
    const Eigen::Vector3d r = ((p - origin) - (p - origin).dot(ez) * ez).normalized();
    e.row(0) = r;
    e.row(2) = ez;
    e.row(1) = ez.cross(r);
  } else {
    const Eigen::Vector3d r = (p - origin).normalized(), phi = ez.cross(r).normalized();
    e.row(0) = r;
    e.row(2) = phi;
    e.row(1) = phi.cross(r);
  }
  return e;
}

// A 2 kg mass on stiffnesses 1e5, 4e5, 9e5 along the rows of `e`: √(k_i/m) along each (closed
// form, to round-off).
void expect_modes_along(const RotorModel& model, const Eigen::Matrix3d& e) {
  const std::vector<Mode> m = modes(model);
  ASSERT_EQ(m.size(), 3u);
  const double k[] = {1e5, 4e5, 9e5};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(m[static_cast<std::size_t>(i)].natural_frequency, std::sqrt(k[i] / 2.0),
                1e-10 * std::sqrt(k[i] / 2.0));
    const Eigen::Vector3d u = m[static_cast<std::size_t>(i)].shape.head<3>().real();
    EXPECT_NEAR(std::abs(u.normalized().dot(e.row(i).transpose())), 1.0, 1e-12) << i;
  }
}

// A cylindrical or spherical displacement system gives each grid its directions at the grid:
// (e_R, e_θ, e_z) or (e_R, e_θ, e_φ), found here by projection (curved_directions). The mass on
// springs along them vibrates at √(k_i/m) along each (closed form, to round-off).
TEST(GridDisplacementSystem, CylindricalAndSphericalSystemsGiveTheGridsDirections) {
  const std::string& systems = kCurvedSystems;
  const Eigen::Vector3d p(2.5, -0.7, 1.1);
  for (const int cd : {8, 9}) {
    SCOPED_TRACE(cd);
    const NastranImport deck = import_nastran_string(
        fmt::format("SOL 103\nCEND\nSPC = 1\nBEGIN BULK\nGRID,1,,{:#.6g},{:#.6g},{:#.6g},{}\n",
                    p.x(), p.y(), p.z(), cd) +
            systems + "CONM2,10,1,,2.\nSPC1,1,456,1\n" + kSprings + "ENDDATA\n",
        "curved.bdf", UnitSystem::SI);
    expect_modes_along(deck.model, curved_directions(cd == 8, p));
  }
  // On the cylinder's axis the radial direction is undefined: an error at the GRID's CD.
  const std::string on_axis = error("SOL 103\nCEND\nBEGIN BULK\nGRID,1,,1.,1.,3.,8\n" + systems +
                                    "CONM2,10,1,,2.\nENDDATA\n");
  EXPECT_NE(on_axis.find("lies on the polar axis of this cylindrical system"), std::string::npos)
      << on_axis;
}

// A grounded CBUSH whose CID is cylindrical or spherical takes the system's directions at GA, as
// CBUSH's definition locates a curvilinear CID (OptiStruct's CBUSH remarks): its K1, K2, K3
// along e_R, e_θ and e_z (or e_φ) there, found by projection (curved_directions), so that the
// mass on it vibrates at √(k_i/m) along each.
TEST(GridDisplacementSystem, ACbushInACylindricalOrSphericalSystemActsAlongItsDirectionsAtGa) {
  const std::string& systems = kCurvedSystems;
  const Eigen::Vector3d p(2.5, -0.7, 1.1);
  for (const int cid : {8, 9}) {
    SCOPED_TRACE(cid);
    const NastranImport deck = import_nastran_string(
        fmt::format("SOL 103\nCEND\nSPC = 1\nBEGIN BULK\nGRID,1,,{:#.6g},{:#.6g},{:#.6g}\n", p.x(),
                    p.y(), p.z()) +
            systems +
            fmt::format("CONM2,10,1,,2.\nSPC1,1,456,1\nPBUSH,20,K,1.+5,4.+5,9.+5\n"
                        "CBUSH,21,20,1,,,,,{}\nENDDATA\n",
                        cid),
        "bush.bdf", UnitSystem::SI);
    expect_modes_along(deck.model, curved_directions(cid == 8, p));
  }
  // GA on the cylinder's axis: an error at CID.
  const std::string on_axis =
      error("SOL 103\nCEND\nBEGIN BULK\nGRID,1,,1.,1.,3.\n" + systems +
            "CONM2,10,1,,2.\nPBUSH,20,K,1.+5,4.+5,9.+5\nCBUSH,21,20,1,,,,,8\nENDDATA\n");
  EXPECT_NE(on_axis.find("grid GA lies on the polar axis of this cylindrical system"),
            std::string::npos)
      << on_axis;
}

// A CONM2 in a rectangular system CID gives its offset and inertia in that system: the same
// mass as the CONM2 whose offset and inertia are turned into the basic system by hand.
TEST(GridDisplacementSystem, AConm2InASystemIsTheTurnedBasicOne) {
  const Eigen::Matrix3d a = system5();  // rows: the system's axes in the basic one
  const Eigen::Vector3d x(0.3, -0.2, 0.5), xb = a.transpose() * x;
  Eigen::Matrix3d j;
  j << 2.0, -0.1, -0.2, -0.1, 3.0, -0.3, -0.2, -0.3, 4.0;
  const Eigen::Matrix3d jb = a.transpose() * j * a;
  const auto mass = [&](const std::string& conm2) {
    const NastranImport d =
        import_nastran_string("SOL 103\nCEND\nBEGIN BULK\nGRID,1,,0.,0.,0.\n" + cord2r_5() + conm2 +
                                  "CELAS2,21,1.,1,1\nENDDATA\n",
                              "conm2.bdf", UnitSystem::SI);
    return Matrix(assemble(d.model).mass);
  };
  const auto card = [](int cid, const Eigen::Vector3d& off, const Eigen::Matrix3d& i) {
    // NASTRAN's I21, I31, I32 are the negated off-diagonal terms.
    return fmt::format(
        "CONM2,10,1,{},3.,{:#.17g},{:#.17g},{:#.17g}\n,{:#.17g},{:#.17g},{:#.17g},"
        "{:#.17g},{:#.17g},{:#.17g}\n",
        cid, off.x(), off.y(), off.z(), i(0, 0), -i(1, 0), i(1, 1), -i(2, 0), -i(2, 1), i(2, 2));
  };
  const Matrix turned = mass(card(5, x, j)), basic = mass(card(0, xb, jb));
  EXPECT_LE((turned - basic).norm(), 1e-12 * basic.norm());
}

// A CONM2 or CONM1 whose CID is cylindrical or spherical gives its offset and inertia in that
// system's directions at its grid (the local Cartesian system there, as OptiStruct's and
// Autodesk Nastran's CONM2 remarks put it): the same mass as the card in a rectangular system
// whose axes are those directions, found by projection (curved_directions).
TEST(GridDisplacementSystem, AMassInACylindricalOrSphericalSystemTakesItsDirectionsAtTheGrid) {
  const Eigen::Vector3d p(2.5, -0.7, 1.1);
  const auto mass = [&](const std::string& cards) {
    const NastranImport d = import_nastran_string(
        fmt::format("SOL 103\nCEND\nBEGIN BULK\nGRID,1,,{:#.17g},{:#.17g},{:#.17g}\n", p.x(), p.y(),
                    p.z()) +
            kCurvedSystems + cards + "CELAS2,21,1.,1,1\nENDDATA\n",
        "mass.bdf", UnitSystem::SI);
    return Matrix(assemble(d.model).mass);
  };
  for (const int cid : {8, 9}) {
    SCOPED_TRACE(cid);
    const Eigen::Matrix3d e = curved_directions(cid == 8, p);
    const std::string local =
        fmt::format("CORD2R,7,,0.,0.,0.,{:#.17g},{:#.17g},{:#.17g}\n,{:#.17g},{:#.17g},{:#.17g}\n",
                    e(2, 0), e(2, 1), e(2, 2), e(0, 0), e(0, 1), e(0, 2));
    const auto conm2 = [](int system) {
      return fmt::format("CONM2,10,1,{},3.,.3,-.2,.5\n,2.,.1,3.,.2,.3,4.\n", system);
    };
    const auto conm1 = [](int system) {
      return fmt::format(
          "CONM1,10,1,{},2.,.1,3.,.2,.3\n,4.,.01,.02,.03,1.,.04,.05,.06\n"
          ",.07,2.,.08,.09,.1,.11,.12,3.\n",
          system);
    };
    for (const auto& card : {std::function<std::string(int)>(conm2), {conm1}}) {
      const Matrix curved = mass(card(cid)), rectangular = mass(local + card(7));
      EXPECT_LE((curved - rectangular).norm(), 1e-12 * rectangular.norm());
    }
  }
  // A grid on the cylinder's axis has no radial direction: an error at CID.
  const std::string on_axis = error("SOL 103\nCEND\nBEGIN BULK\nGRID,1,,1.,1.,3.\n" +
                                    kCurvedSystems + "CONM2,10,1,8,2.,.1\nENDDATA\n");
  EXPECT_NE(on_axis.find("grid lies on the polar axis of this cylindrical system"),
            std::string::npos)
      << on_axis;
}

// An RBE2 whose CM splits a displaced grid's triplet (grid 2, CD 5, follows grid 1 on its
// component 1 only) is the MPC of that rigid motion, n·u2 = n·u1 + (r × n)·θ1, n system 5's x:
// the same modes, to round-off, and each mode keeps the relation.
TEST(GridDisplacementSystem, AnRbe2OnPartOfADisplacedGridsTripletIsItsRigidMotion) {
  const Eigen::Vector3d n = system5().row(0).transpose(), r(0.3, 0.1, -0.2), arm = r.cross(n);
  const auto deck = [&](const std::string& tie, const std::string& cases) {
    return import_nastran_string("SOL 103\nCEND\nSPC = 1\n" + cases +
                                     "BEGIN BULK\nGRID,1,,0.,0.,0.\nGRID,2,,.3,.1,-.2,5\n" +
                                     cord2r_5() +
                                     "CONM2,10,1,,2.\n,.1,,.2,,,.3\nCONM2,11,2,,1.\n"
                                     "CELAS2,21,1.+5,1,1\nCELAS2,22,2.+5,1,2\nCELAS2,23,3.+5,1,3\n"
                                     "CELAS2,24,1.+4,1,4\nCELAS2,25,2.+4,1,5\nCELAS2,26,3.+4,1,6\n"
                                     "CELAS2,27,4.+5,2,2\nCELAS2,28,9.+5,2,3\nSPC1,1,456,2\n" +
                                     tie + "ENDDATA\n",
                                 "split.bdf", UnitSystem::SI)
        .model;
  };
  const RotorModel rbe2 = deck("RBE2,31,1,1,2\n", "");
  const RotorModel mpc =
      deck(fmt::format("MPC,7,2,1,1.,1,1,{:#.17g}\n,,1,2,{:#.17g},1,3,{:#.17g}\n,,1,4,{:#.17g},1,5,"
                       "{:#.17g}\n,,1,6,{:#.17g}\n",
                       -n.x(), -n.y(), -n.z(), -arm.x(), -arm.y(), -arm.z()),
           "MPC = 7\n");
  EXPECT_EQ(rbe2.constraints().size(), 1u);
  EXPECT_TRUE(rbe2.rigid_links().empty());
  ModalOptions o;
  o.count = 8;
  const LinearRotorSystem sys = build_linear_system(rbe2);
  const std::vector<Mode> a = ModalSolver(sys, o).solve(0.0).modes;
  const std::vector<Mode> b = ModalSolver(build_linear_system(mpc), o).solve(0.0).modes;
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GE(a.size(), 6u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(a[k].natural_frequency, b[k].natural_frequency, 1e-10 * b[k].natural_frequency);
    const Vector u = sys.expand(a[k].shape).real();
    const double lhs = n.dot(u.segment<3>(6)), rhs = n.dot(u.head<3>()) + arm.dot(u.segment<3>(3));
    EXPECT_NEAR(lhs, rhs, 1e-12 * u.norm()) << k;
  }
}

TEST(GridDisplacementSystem, WhatItCannotHoldIsAnErrorAtItsCard) {
  // (One or two skew components held are linear constraints: nastran_constraint_test.cpp.)
  // Held with the two other translations (on two cards), it holds them all: every DOF of the
  // mass is then held.
  EXPECT_NE(error(mass_on_springs(kSprings + "SPC1,1,12,1\nSPC1,1,3,1\n"))
                .find("every DOF of the model is fixed"),
            std::string::npos);
  EXPECT_NE(error(mass_on_springs(kSprings + "TIC,9,1,2,,1.\nTIC,9,1,2,,2.\n"))
                .find("gives grid 1 component 2 twice"),
            std::string::npos);
}

}  // namespace
}  // namespace rubdyn
