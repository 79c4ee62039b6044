#include "rubdyn/elements/element.hpp"

namespace rubdyn {

Matrix Element::mass() const { return zero(); }
Matrix Element::stiffness() const { return zero(); }
Matrix Element::damping() const { return zero(); }
Matrix Element::gyroscopic() const { return zero(); }

}  // namespace rubdyn
