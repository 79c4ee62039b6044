// The models of the published and closed-form verification cases, built in code: the Friswell
// et al. (2010) §5.9 rotor from its reference case file, the Jeffcott disk on springs, and the
// reference rotor on a finer mesh.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn::validation {

/// `dir`/`file_name` parsed (a reference case of tests/data/reference_cases).
nlohmann::json load_reference_case(const std::filesystem::path& dir, const std::string& file_name);

/// The Friswell et al. (2010) §5.9 two-disk rotor of a friswell_5_9_*.json case, SI units,
/// bearings as the case gives them (translational only). `elements_per_segment` subdivides each
/// of the six shaft elements (1 = the book's mesh).
RotorModel friswell_rotor(const nlohmann::json& reference, int elements_per_segment = 1);

/// A rigid disk (mass m, inertias ip, id) on grounded springs: the Jeffcott rotor in x, y (k, c),
/// axial spring k, tilt and torsion springs kr. One node, SI units, no damping model.
RotorModel disk_on_springs(double m, double ip, double id, double k, double c, double kr);

/// The reference rotor (theory.md §8.1: hollow steel shaft 6/5 in, 40 in, the fan disk at node 1,
/// the clamp's 1e10 lbf/in and 1e12 lbf·in/rad springs at the other end) with its shaft in
/// `elements` equal Timoshenko elements (Cowper κ) and 2 % structural damping: nodes 1 … elements+1
/// from the disk, 6·(elements+1) DOFs.
RotorModel refined_reference_rotor(int elements);

}  // namespace rubdyn::validation
