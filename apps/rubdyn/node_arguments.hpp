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

/// ux, uy, uz, rx, ry or rz; throws std::invalid_argument naming the six.
Dof parse_dof(const std::string& text, const std::string& what);

/// The position of node `id` in the model; throws std::invalid_argument "WHAT: the model has no
/// node ID".
Index node_position(const RotorModel& model, int id, const std::string& what);

}  // namespace rubdyn::cli
