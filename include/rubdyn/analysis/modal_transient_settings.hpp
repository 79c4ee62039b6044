// How a modal transient is run (analysis/modal_transient.hpp): its modes and their damping.
#pragma once

#include "rubdyn/core/piecewise_linear.hpp"

namespace rubdyn {

struct ModalTransientSettings {
  int modes = 0;  ///< n ≥ 1: how many of the lowest modes, rigid-body modes included
  /// ζ, each mode's fraction of critical damping, against its frequency (Hz): NASTRAN's SDAMP
  /// table (TABDMP1), held beyond its ends.
  PiecewiseLinear damping_ratio{0.0};
};

}  // namespace rubdyn
