// The rubdyn subcommands: each reads its input, runs one analysis and writes its outputs.
#pragma once

#include "screen.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rubdyn::cli {

struct ModesArgs {
  ScreenOptions screen;
  std::string model;
  std::optional<std::string> units;  ///< a NASTRAN deck's unit system
  std::optional<double> rpm, rad_s;
  int count = 12;
  std::string method = "auto";
  std::string output;
};

struct CampbellArgs {
  ScreenOptions screen;
  std::string model;
  std::optional<std::string> units;  ///< a NASTRAN deck's unit system
  std::string rpm, rad_s;            ///< speed lists (see speed_list.hpp); exactly one is given
  std::string harmonics = "1";
  int count = 8;
  std::string method = "auto";
  std::string output;
  bool no_refine = false;
};

struct StaticArgs {
  ScreenOptions screen;
  std::string model;
  std::optional<std::string> units;  ///< a NASTRAN deck's unit system
  bool gravity = false;
  std::vector<std::string> loads;  ///< "NODE,DOF,VALUE"
  std::string output;
};

struct ImportArgs {
  ScreenOptions screen;
  std::string deck;
  std::optional<std::string> units;  ///< required: the deck's unit system
  std::string output;                ///< default: the deck's name with .toml, here
};

/// `rubdyn import`: a NASTRAN deck written as a TOML model.
int run_import(const ImportArgs& args);

struct ExportArgs {
  ScreenOptions screen;
  std::string model;
  std::optional<std::string> units;  ///< a NASTRAN deck's unit system
  std::optional<double> rpm, rad_s;  ///< the spin speed the damping DMIG holds Ω G at
  std::vector<int> boundary;         ///< node ids to condense onto (Guyan); empty: all
  std::string output;                ///< default: the model's name with .bdf, here
};

/// `rubdyn export`: a model written as a NASTRAN deck (grids, SPC1, RBE2, DMIG matrices).
int run_export(const ExportArgs& args);

/// `units`: a NASTRAN deck's unit system (--units).
int run_check(const std::string& model, const std::optional<std::string>& units, bool quiet);
int run_modes(const ModesArgs& args);
int run_campbell(const CampbellArgs& args);
int run_static(const StaticArgs& args);

}  // namespace rubdyn::cli
