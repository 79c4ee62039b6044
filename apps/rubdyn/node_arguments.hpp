// Nodes and DOFs named on the command line (`--load 3,uy,100`, `--force 1,ux`): the user's node
// ids turned into the model's node positions, with messages that quote the option.
#pragma once

#include <string>
#include <vector>

#include "rubdyn/core/types.hpp"
#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn::cli {

/// The fields of "A,B,C" (empty fields kept).
std::vector<std::string> split_fields(const std::string& text);

/// A node id; throws std::invalid_argument "WHAT: 'TEXT' is not a node number".
int parse_node_id(const std::string& text, const std::string& what);

/// A DOF of `model` by name, as its rotor-frame DOF kind: ux, uy, uz, rx, ry or rz (global) when
/// its rotor frame is aligned, ux' … rz' (the rotor frame's) when it is skew; throws
/// std::invalid_argument naming the six.
Dof model_dof(const RotorModel& model, const std::string& text, const std::string& what);

/// The position of node `id` in the model; throws std::invalid_argument "WHAT: the model has no
/// node ID".
Index node_position(const RotorModel& model, int id, const std::string& what);

}  // namespace rubdyn::cli
